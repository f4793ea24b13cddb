# rodflow figure 'stiffness_values': data inline; render with gnuplot 5
$data0 << EOD
50000 0.7126744111 0.01190200967
500000 0.7047911467 0.005312038995
5000000 0.6088297468 0.009306156697
50000000 0.6306526882 0.02058076187
EOD
$data1 << EOD
50000 0.5097081276 0.0007469157207
500000 0.499296698 0.001156643926
5000000 0.5063056392 0.002192102411
50000000 0.4992201216 0.0008478084953
EOD
$data2 << EOD
50000 0.3594634454 0.04508209272
500000 0.3033474689 0.0287668791
5000000 0.3450745526 0.02158553956
50000000 0.3633552351 0.02905353659
EOD
set title "S, phi and k against kn (dt = t_c/50)" noenhanced
set xlabel "kn (m g / d)" noenhanced
set ylabel "value" noenhanced
set key outside right top box
set grid
set logscale x
plot $data0 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "S" noenhanced, \
     $data1 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "phi" noenhanced, \
     $data2 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "k" noenhanced
