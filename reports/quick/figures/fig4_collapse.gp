# rodflow figure 'fig4_collapse': data inline; render with gnuplot 5
$data0 << EOD
0.2869360824 -0.1424899659
0.1683972618 -0.0796641682
EOD
$data1 << EOD
0.2268918289 -0.1111283525
0.1913044389 -0.1035579374
EOD
$data2 << EOD
0.2058412019 -0.10311411
EOD
$data3 << EOD
0.07269139617 -0.02917383239
0.143450698 -0.07976727987
0.2162707511 -0.1240284931
EOD
$data4 << EOD
0.04145512813 -0.02167668005
0.1296158626 -0.05616455017
0.3926257154 -0.1598309441
EOD
set title "Collapse omega_paper/alpha, alpha = 1 - S^b, b = 2.31 (paper Fig. 4)" noenhanced
set xlabel "gdot [sqrt(g/d)]" noenhanced
set ylabel "omega_paper / alpha" noenhanced
set key outside right top box
set grid
plot $data0 using 1:2 with points pt 7 ps 0.8 title "cs_R1.8 (R = 1.8)" noenhanced, \
     $data1 using 1:2 with points pt 7 ps 0.8 title "cs_R2 (R = 2)" noenhanced, \
     $data2 using 1:2 with points pt 7 ps 0.8 title "cs_R3 (R = 3)" noenhanced, \
     $data3 using 1:2 with points pt 7 ps 0.8 title "liggghts_cs_R2 (R = 2)" noenhanced, \
     $data4 using 1:2 with points pt 7 ps 0.8 title "liggghts_ss_R2 (R = 2)" noenhanced, \
     -0.5*x with lines dt 2 lw 2 title "-gdot/2" noenhanced
