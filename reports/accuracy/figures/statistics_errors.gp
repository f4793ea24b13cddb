# rodflow figure 'statistics_errors': data inline; render with gnuplot 5
$data0 << EOD
37.996626 0.01559684785
40.99635963 0.009724488038
47.4957825 0.01086770343
60.00008487 0.0132454915
EOD
$data1 << EOD
37.996626 0.009658557961
40.99635963 0.005344431996
47.4957825 0.007539583116
60.00008487 0.008998465235
EOD
$data2 << EOD
37.996626 0.03328850023
40.99635963 0.03056256132
47.4957825 0.03254860835
60.00008487 0.02072821256
EOD
$data3 << EOD
EOD
$data4 << EOD
EOD
$data5 << EOD
EOD
$data6 << EOD
37.9949495 0.003064996375
40.99455078 0.00481548609
47.49368688 0.005173811816
60.00001534 0.007609467163
EOD
$data7 << EOD
37.9949495 0.005909033617
40.99455078 0.003364850985
47.49368688 0.006008723662
60.00001534 0.01071899974
EOD
$data8 << EOD
37.9949495 0.0666387659
40.99455078 0.07267202295
47.49368688 0.04647567425
60.00001534 0.03985190501
EOD
$data9 << EOD
38.00092038 0.0154516942
41.00099304 0.02561707349
47.00113836 0.0524950731
60.00001899 0.05284562587
EOD
$data10 << EOD
38.00092038 0.05780461441
41.00099304 0.03964283171
47.00113836 0.04018409305
60.00001899 0.0219491219
EOD
$data11 << EOD
38.00092038 0.1328093337
41.00099304 0.08891551699
47.00113836 0.03877913695
60.00001899 0.01852537837
EOD
$data12 << EOD
EOD
$data13 << EOD
EOD
$data14 << EOD
21.0009936 0.112797491
22.00104091 0.1366786552
24.5011592 0.1487881054
30.00003073 0.1304637281
EOD
$data15 << EOD
EOD
$data16 << EOD
EOD
$data17 << EOD
EOD
set title "Statistical error against run cost" noenhanced
set xlabel "simulated time of the run (wall time not recorded in the trajectories)" noenhanced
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
