# rodflow figure 'statistics_errors': data inline; render with gnuplot 5
$data0 << EOD
95.45522188 0.01559684785
102.9911604 0.009724488038
119.3190274 0.01086770343
150.732368 0.0132454915
EOD
$data1 << EOD
95.45522188 0.009658557961
102.9911604 0.005344431996
119.3190274 0.007539583116
150.732368 0.008998465235
EOD
$data2 << EOD
95.45522188 0.03328850023
102.9911604 0.03056256132
119.3190274 0.03254860835
150.732368 0.02072821256
EOD
$data3 << EOD
EOD
$data4 << EOD
EOD
$data5 << EOD
EOD
$data6 << EOD
79.3690883 0.003064996375
85.63506896 0.00481548609
99.21136038 0.005173811816
125.3363033 0.007609467163
EOD
$data7 << EOD
79.3690883 0.005909033617
85.63506896 0.003364850985
99.21136038 0.006008723662
125.3363033 0.01071899974
EOD
$data8 << EOD
79.3690883 0.0666387659
85.63506896 0.07267202295
99.21136038 0.04647567425
125.3363033 0.03985190501
EOD
$data9 << EOD
115.1937233 0.0154516942
124.2879646 0.02561707349
142.4764472 0.0524950731
181.8804786 0.05284562587
EOD
$data10 << EOD
115.1937233 0.05780461441
124.2879646 0.03964283171
142.4764472 0.04018409305
181.8804786 0.0219491219
EOD
$data11 << EOD
115.1937233 0.1328093337
124.2879646 0.08891551699
142.4764472 0.03877913695
181.8804786 0.01852537837
EOD
$data12 << EOD
EOD
$data13 << EOD
EOD
$data14 << EOD
75.63601462 0.112797491
79.2377296 0.1366786552
88.24201706 0.1487881054
108.046448 0.1304637281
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
