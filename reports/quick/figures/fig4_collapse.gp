# rodflow figure 'fig4_collapse': data inline; render with gnuplot 5
$data0 << EOD
0.2410013488 -0.1161866555
0.2128526407 -0.1116337264
EOD
$data1 << EOD
0.2363450699 -0.1109546005
0.1606275805 -0.08242863958
EOD
$data2 << EOD
0.2835306367 -0.1435498055
EOD
$data3 << EOD
0.07269139617 -0.02859740452
0.143450698 -0.07832501955
0.2162707511 -0.1210969949
EOD
$data4 << EOD
0.04145512813 -0.02127572221
0.1296158626 -0.05535065326
0.3926257154 -0.1577105416
EOD
set title "Collapse omega_paper/alpha, alpha = 1 - S^b, b = 2.42 (paper Fig. 4)" noenhanced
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
