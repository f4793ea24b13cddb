# rodflow figure 'fig4_collapse_log': data inline; render with gnuplot 5
$data0 << EOD
0.2090228479 0.1181462374
0.1842366754 0.09292925562
EOD
$data1 << EOD
0.1836799316 0.09491849929
0.2406072968 0.1207553685
EOD
$data2 << EOD
0.2769850648 0.1269972428
EOD
$data3 << EOD
0.07269139617 0.0308007511
0.143450698 0.08385921977
0.2162707511 0.1322245051
EOD
$data4 << EOD
0.04145512813 0.02281271025
0.1296158626 0.05850696084
0.3926257154 0.1659711401
EOD
set title "|omega_paper/alpha| vs gdot, log-log (paper Fig. 4 inset)" noenhanced
set xlabel "gdot [sqrt(g/d)]" noenhanced
set ylabel "|omega_paper / alpha|" noenhanced
set key outside right top box
set grid
set logscale x
set logscale y
plot $data0 using 1:2 with points pt 7 ps 0.8 title "cs_R1.8 (R = 1.8)" noenhanced, \
     $data1 using 1:2 with points pt 7 ps 0.8 title "cs_R2 (R = 2)" noenhanced, \
     $data2 using 1:2 with points pt 7 ps 0.8 title "cs_R3 (R = 3)" noenhanced, \
     $data3 using 1:2 with points pt 7 ps 0.8 title "liggghts_cs_R2 (R = 2)" noenhanced, \
     $data4 using 1:2 with points pt 7 ps 0.8 title "liggghts_ss_R2 (R = 2)" noenhanced, \
     0.5*x with lines dt 2 lw 2 title "gdot/2" noenhanced
