# rodflow figure 'fig4_collapse': data inline; render with gnuplot 5
$data0 << EOD
0.2404531128 -0.1202265564
EOD
$data1 << EOD
0.07269139617 -0.02718892673
0.143450698 -0.07482335662
0.2162707511 -0.1138500079
EOD
$data2 << EOD
0.04145512813 -0.02030060584
0.1296158626 -0.05340863122
0.3926257154 -0.1526884665
EOD
set title "Collapse omega_paper/alpha, alpha = 1 - S^b, b = 2.75 (paper Fig. 4)" noenhanced
set xlabel "gdot [sqrt(g/d)]" noenhanced
set ylabel "omega_paper / alpha" noenhanced
set key outside right top box
set grid
plot $data0 using 1:2 with points pt 7 ps 0.8 title "cs_R1.8 (R = 1.8)" noenhanced, \
     $data1 using 1:2 with points pt 7 ps 0.8 title "liggghts_cs_R2 (R = 2)" noenhanced, \
     $data2 using 1:2 with points pt 7 ps 0.8 title "liggghts_ss_R2 (R = 2)" noenhanced, \
     -0.5*x with lines dt 2 lw 2 title "-gdot/2" noenhanced
