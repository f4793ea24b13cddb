# rodflow figure 'stiffness_values': data inline; render with gnuplot 5
$data0 << EOD
50000 0.6110758889 0.006044826172
500000 0.5589344528 0.008953734113
50000000 0.6106847933 0.01216047997
EOD
$data1 << EOD
50000 0.4992919173 0.0009975703413
500000 0.4991578433 0.002086891556
5000000 0.4992844878 0.001171427688
50000000 0.5049820023 0.001154698594
EOD
$data2 << EOD
50000 0.344639361 0.01960741007
500000 0.331991646 0.04065456108
5000000 0.3931570322 0.05791851033
50000000 0.3114524293 0.03461383044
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
