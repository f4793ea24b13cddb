# rodflow figure 'dt_errors': data inline; render with gnuplot 5
$data0 << EOD
0.1045743028 0.01884065171
0.4404574595 0.005160157003
1.504700696 0.0008143627394
2.887943945 0.0002068306
5.775423729 5.133202852e-05
EOD
$data1 << EOD
0.1045743028 0.05440490507
0.4404574595 0.005500624554
1.504700696 0.0008410950795
2.887943945 0.0002072039078
5.775423729 5.142456166e-05
EOD
$data2 << EOD
0.1045743028 0.003281408767
0.4404574595 0.0007466582482
1.504700696 0.000108103087
2.887943945 2.634135677e-05
5.775423729 6.440876741e-06
EOD
$data3 << EOD
0.1045743028 0.003636099666
0.4404574595 0.0007803191199
1.504700696 0.0001101815165
2.887943945 2.637033214e-05
5.775423729 6.447593534e-06
EOD
$data4 << EOD
0.1045743028 0.00326857936
0.4404574595 0.0002440534523
1.504700696 8.809350093e-05
2.887943945 4.258185258e-05
5.775423729 1.971694659e-05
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
