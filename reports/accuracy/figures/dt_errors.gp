# rodflow figure 'dt_errors': data inline; render with gnuplot 5
$data0 << EOD
0.6633544939 0.01884065171
4.481348544 0.005160157003
5.345443875 0.0008143627394
11.84696542 0.0002068306
10.41966244 5.133202852e-05
EOD
$data1 << EOD
0.6633544939 0.05440490507
4.481348544 0.005500624554
5.345443875 0.0008410950795
11.84696542 0.0002072039078
10.41966244 5.142456166e-05
EOD
$data2 << EOD
0.6633544939 0.003281408767
4.481348544 0.0007466582482
5.345443875 0.000108103087
11.84696542 2.634135677e-05
10.41966244 6.440876741e-06
EOD
$data3 << EOD
0.6633544939 0.003636099666
4.481348544 0.0007803191199
5.345443875 0.0001101815165
11.84696542 2.637033214e-05
10.41966244 6.447593534e-06
EOD
$data4 << EOD
0.6633544939 0.0006254288289
4.481348544 0.000220707123
5.345443875 8.099307511e-05
11.84696542 3.694531027e-05
10.41966244 1.858193491e-05
EOD
set title "DEM time step: error against cost" noenhanced
set xlabel "wall seconds per simulated time unit (sheared cell, 61 clumps)" noenhanced
set ylabel "|relative error|" noenhanced
set key outside right top box
set grid
set logscale x
set logscale y
plot $data0 using 1:2 with linespoints pt 7 ps 0.8 title "e sphere-wall" noenhanced, \
     $data1 using 1:2 with linespoints pt 7 ps 0.8 title "e sphere-sphere" noenhanced, \
     $data2 using 1:2 with linespoints pt 7 ps 0.8 title "t_c sphere-wall" noenhanced, \
     $data3 using 1:2 with linespoints pt 7 ps 0.8 title "t_c sphere-sphere" noenhanced, \
     $data4 using 1:2 with linespoints pt 7 ps 0.8 title "ledger closure (e=1, mu=0)" noenhanced
