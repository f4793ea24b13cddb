# rodflow figure 'dt_errors': data inline; render with gnuplot 5
$data0 << EOD
0.1903243193 0.01884065171
0.3061887596 0.005160157003
0.8334951494 0.0008143627394
1.948365248 0.0002068306
3.596447435 5.133202852e-05
EOD
$data1 << EOD
0.1903243193 0.05440490507
0.3061887596 0.005500624554
0.8334951494 0.0008410950795
1.948365248 0.0002072039078
3.596447435 5.142456166e-05
EOD
$data2 << EOD
0.1903243193 0.003281408767
0.3061887596 0.0007466582482
0.8334951494 0.000108103087
1.948365248 2.634135677e-05
3.596447435 6.440876741e-06
EOD
$data3 << EOD
0.1903243193 0.003636099666
0.3061887596 0.0007803191199
0.8334951494 0.0001101815165
1.948365248 2.637033214e-05
3.596447435 6.447593534e-06
EOD
$data4 << EOD
0.1903243193 0.002047246945
0.3061887596 0.0003678182018
0.8334951494 8.799797553e-05
1.948365248 4.270074514e-05
3.596447435 1.97257754e-05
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
