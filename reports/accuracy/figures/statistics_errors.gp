# rodflow figure 'statistics_errors': data inline; render with gnuplot 5
$data0 << EOD
EOD
$data1 << EOD
EOD
$data2 << EOD
408.4170443 0.01634074819
425.2013064 0.01599739158
458.7698306 0.02638511335
531.4921504 0.02239412419
EOD
set title "Statistical error against run cost" noenhanced
set xlabel "wall seconds of the run" noenhanced
set ylabel "standard error" noenhanced
set key outside right top box
set grid
set logscale x
set logscale y
plot $data0 using 1:2 with linespoints pt 7 ps 0.8 title "cs_R2 S_err" noenhanced, \
     $data1 using 1:2 with linespoints pt 7 ps 0.8 title "cs_R2 theta_bar_err / 100 deg" noenhanced, \
     $data2 using 1:2 with linespoints pt 7 ps 0.8 title "cs_R2 k_err" noenhanced
