# rodflow figure 'fig4_collapse_log': data inline; render with gnuplot 5
$data0 << EOD
0.1629663342 0.09979082025
0.1751001381 0.08645272723
EOD
$data1 << EOD
0.1676457298 0.0784433812
EOD
$data2 << EOD
0.189896119 0.09743168195
EOD
$data3 << EOD
0.1943484657 0.09679741141
0.200791176 0.09396910007
EOD
$data4 << EOD
0.2009421459 0.09534396813
0.2217383795 0.1141415656
EOD
$data5 << EOD
0.2513435664 0.1231332776
0.1462613379 0.07089765419
EOD
$data6 << EOD
0.2869360824 0.1342442848
0.1683972618 0.07560108122
EOD
$data7 << EOD
0.2060572986 0.08808330271
0.1675860152 0.0876928435
EOD
$data8 << EOD
0.2102559332 0.1104653914
0.2018832935 0.1091283645
EOD
$data9 << EOD
0.2268918289 0.1046464172
0.1913044389 0.09736649952
EOD
$data10 << EOD
0.2320456832 0.0981237848
0.1344795823 0.07788526096
EOD
$data11 << EOD
0.2025717617 0.1136309677
0.1672734201 0.09931457006
EOD
$data12 << EOD
0.2058412019 0.09663690916
EOD
$data13 << EOD
0.310849699 0.1205391375
EOD
$data14 << EOD
0.2454942883 0.103760003
EOD
$data15 << EOD
0.07269139617 0.0279769557
0.143450698 0.07677814178
0.2162707511 0.1179210749
EOD
$data16 << EOD
0.04145512813 0.02084527771
0.1296158626 0.05448617173
0.3926257154 0.1554677172
EOD
set title "|omega_paper/alpha| vs gdot, log-log (paper Fig. 4 inset)" noenhanced
set xlabel "gdot [sqrt(g/d)]" noenhanced
set ylabel "|omega_paper / alpha|" noenhanced
set key outside right top box
set grid
set logscale x
set logscale y
plot $data0 using 1:2 with points pt 7 ps 0.8 title "cs_R1.r1 (R = 1)" noenhanced, \
     $data1 using 1:2 with points pt 7 ps 0.8 title "cs_R1.r2 (R = 1)" noenhanced, \
     $data2 using 1:2 with points pt 7 ps 0.8 title "cs_R1.r3 (R = 1)" noenhanced, \
     $data3 using 1:2 with points pt 7 ps 0.8 title "cs_R1.5.r1 (R = 1.5)" noenhanced, \
     $data4 using 1:2 with points pt 7 ps 0.8 title "cs_R1.5.r2 (R = 1.5)" noenhanced, \
     $data5 using 1:2 with points pt 7 ps 0.8 title "cs_R1.5.r3 (R = 1.5)" noenhanced, \
     $data6 using 1:2 with points pt 7 ps 0.8 title "cs_R1.8.r1 (R = 1.8)" noenhanced, \
     $data7 using 1:2 with points pt 7 ps 0.8 title "cs_R1.8.r2 (R = 1.8)" noenhanced, \
     $data8 using 1:2 with points pt 7 ps 0.8 title "cs_R1.8.r3 (R = 1.8)" noenhanced, \
     $data9 using 1:2 with points pt 7 ps 0.8 title "cs_R2.r1 (R = 2)" noenhanced, \
     $data10 using 1:2 with points pt 7 ps 0.8 title "cs_R2.r2 (R = 2)" noenhanced, \
     $data11 using 1:2 with points pt 7 ps 0.8 title "cs_R2.r3 (R = 2)" noenhanced, \
     $data12 using 1:2 with points pt 7 ps 0.8 title "cs_R3.r1 (R = 3)" noenhanced, \
     $data13 using 1:2 with points pt 7 ps 0.8 title "cs_R3.r2 (R = 3)" noenhanced, \
     $data14 using 1:2 with points pt 7 ps 0.8 title "cs_R3.r3 (R = 3)" noenhanced, \
     $data15 using 1:2 with points pt 7 ps 0.8 title "liggghts_cs_R2 (R = 2)" noenhanced, \
     $data16 using 1:2 with points pt 7 ps 0.8 title "liggghts_ss_R2 (R = 2)" noenhanced, \
     0.5*x with lines dt 2 lw 2 title "gdot/2" noenhanced
