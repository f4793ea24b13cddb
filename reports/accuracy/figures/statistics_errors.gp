# rodflow figure 'statistics_errors': data inline; render with gnuplot 5
$data0 << EOD
65.96287358 0.005111809095
71.17046887 0.008550986309
82.45359198 0.007752668703
104.1613014 0.01284905907
EOD
$data1 << EOD
65.96287358 0.0021188976
71.17046887 0.01051695141
82.45359198 0.01592235378
104.1613014 0.01045393291
EOD
$data2 << EOD
65.96287358 0.1197231642
71.17046887 0.05206000398
82.45359198 0.03797428354
104.1613014 0.02264667219
EOD
$data3 << EOD
EOD
$data4 << EOD
EOD
$data5 << EOD
EOD
$data6 << EOD
52.30982633 0.005252748239
56.43954946 0.002976486531
65.38728291 0.01880985039
82.60546265 0.01894257687
EOD
$data7 << EOD
52.30982633 0.002997756988
56.43954946 0.002303935489
65.38728291 0.00609346471
82.60546265 0.0124055987
EOD
$data8 << EOD
52.30982633 0.06992613444
56.43954946 0.0487566144
65.38728291 0.04203437149
82.60546265 0.02610134658
EOD
$data9 << EOD
63.79901796 0.03822766728
68.83578253 0.02749455717
78.90931168 0.03493656398
100.7328836 0.04799982018
EOD
$data10 << EOD
63.79901796 0.01894258077
68.83578253 0.05364528464
78.90931168 0.07652832419
100.7328836 0.05496474495
EOD
$data11 << EOD
63.79901796 0.05368530581
68.83578253 0.02989310032
78.90931168 0.03889062892
100.7328836 0.06274796801
EOD
$data12 << EOD
44.44008995 0.004505741567
46.55628471 0.007066266194
51.84677161 0.00876973057
EOD
$data13 << EOD
44.44008995 0.02210476408
46.55628471 0.01934113812
51.84677161 0.11317881
EOD
$data14 << EOD
44.44008995 0.1034922454
46.55628471 0.09930989212
51.84677161 0.08910320576
63.48290418 0.05446824564
EOD
$data15 << EOD
EOD
$data16 << EOD
EOD
$data17 << EOD
EOD
set title "Statistical error against run cost" noenhanced
set xlabel "wall seconds of the run" noenhanced
set ylabel "standard error" noenhanced
set key outside right top box
set grid
set logscale x
set logscale y
plot $data0 using 1:2 with linespoints pt 7 ps 0.8 title "cs_R1.8 S_err" noenhanced, \
     $data1 using 1:2 with linespoints pt 7 ps 0.8 title "cs_R1.8 theta_bar_err / 100 deg" noenhanced, \
     $data2 using 1:2 with linespoints pt 7 ps 0.8 title "cs_R1.8 k_err" noenhanced, \
     $data3 using 1:2 with linespoints pt 7 ps 0.8 title "liggghts_ss_R2 S_err" noenhanced, \
     $data4 using 1:2 with linespoints pt 7 ps 0.8 title "liggghts_ss_R2 theta_bar_err / 100 deg" noenhanced, \
     $data5 using 1:2 with linespoints pt 7 ps 0.8 title "liggghts_ss_R2 k_err" noenhanced, \
     $data6 using 1:2 with linespoints pt 7 ps 0.8 title "cs_R2 S_err" noenhanced, \
     $data7 using 1:2 with linespoints pt 7 ps 0.8 title "cs_R2 theta_bar_err / 100 deg" noenhanced, \
     $data8 using 1:2 with linespoints pt 7 ps 0.8 title "cs_R2 k_err" noenhanced, \
     $data9 using 1:2 with linespoints pt 7 ps 0.8 title "cs_R3 S_err" noenhanced, \
     $data10 using 1:2 with linespoints pt 7 ps 0.8 title "cs_R3 theta_bar_err / 100 deg" noenhanced, \
     $data11 using 1:2 with linespoints pt 7 ps 0.8 title "cs_R3 k_err" noenhanced, \
     $data12 using 1:2 with linespoints pt 7 ps 0.8 title "cs_R1 S_err" noenhanced, \
     $data13 using 1:2 with linespoints pt 7 ps 0.8 title "cs_R1 theta_bar_err / 100 deg" noenhanced, \
     $data14 using 1:2 with linespoints pt 7 ps 0.8 title "cs_R1 k_err" noenhanced, \
     $data15 using 1:2 with linespoints pt 7 ps 0.8 title "liggghts_cs_R2 S_err" noenhanced, \
     $data16 using 1:2 with linespoints pt 7 ps 0.8 title "liggghts_cs_R2 theta_bar_err / 100 deg" noenhanced, \
     $data17 using 1:2 with linespoints pt 7 ps 0.8 title "liggghts_cs_R2 k_err" noenhanced
