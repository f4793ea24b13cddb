# rodflow figure 'dt_errors': data inline; render with gnuplot 5
$data0 << EOD
0.07697166459 0.01884065171
0.1419126081 0.005160157003
0.3504260817 0.0008143627394
0.6977113293 0.0002068306
1.743803003 5.133202852e-05
EOD
$data1 << EOD
0.07697166459 0.05440490507
0.1419126081 0.005500624554
0.3504260817 0.0008410950795
0.6977113293 0.0002072039078
1.743803003 5.142456166e-05
EOD
$data2 << EOD
0.07697166459 0.003281408767
0.1419126081 0.0007466582482
0.3504260817 0.000108103087
0.6977113293 2.634135677e-05
1.743803003 6.440876741e-06
EOD
$data3 << EOD
0.07697166459 0.003636099666
0.1419126081 0.0007803191199
0.3504260817 0.0001101815165
0.6977113293 2.637033214e-05
1.743803003 6.447593534e-06
EOD
$data4 << EOD
0.07697166459 0.001588210722
0.1419126081 0.0002709476697
0.3504260817 8.818748192e-05
0.6977113293 4.256620459e-05
1.743803003 1.971632854e-05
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
