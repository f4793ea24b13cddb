# rodflow figure 'stiffness_values': data inline; render with gnuplot 5
$data0 << EOD
EOD
$data1 << EOD
EOD
$data2 << EOD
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
