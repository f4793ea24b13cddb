# rodflow figure 'fig4_collapse_log': data inline; render with gnuplot 5
$data0 << EOD
0.3052401522 0.1526200761
EOD
$data1 << EOD
0.07269139617 0.0286141889
0.143450698 0.0783669491
0.2162707511 0.1211825985
EOD
$data2 << EOD
0.04145512813 0.02128738372
0.1296158626 0.05537421332
0.3926257154 0.1577718081
EOD
set title "|omega_paper/alpha| vs gdot, log-log (paper Fig. 4 inset)" noenhanced
set xlabel "gdot [sqrt(g/d)]" noenhanced
set ylabel "|omega_paper / alpha|" noenhanced
set key outside right top box
set grid
set logscale x
set logscale y
plot $data0 using 1:2 with points pt 7 ps 0.8 title "cs_R3 (R = 3)" noenhanced, \
     $data1 using 1:2 with points pt 7 ps 0.8 title "liggghts_cs_R2 (R = 2)" noenhanced, \
     $data2 using 1:2 with points pt 7 ps 0.8 title "liggghts_ss_R2 (R = 2)" noenhanced, \
     0.5*x with lines dt 2 lw 2 title "gdot/2" noenhanced
