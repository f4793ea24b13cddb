# rodflow figure 'stiffness_values': data inline; render with gnuplot 5
$data0 << EOD
50000 0.6818252697 0.01878029141
500000 0.5915895565 0.01193248075
5000000 0.60777303 0.01830850985
50000000 0.6656344242 0.004429652474
EOD
$data1 << EOD
50000 0.5090920698 0.001269152877
500000 0.5061453943 0.0009801672387
5000000 0.502986774 0.001704217599
50000000 0.4991682897 0.001431607965
EOD
$data2 << EOD
50000 0.3377109557 0.01940100694
500000 0.3435896984 0.03113995356
5000000 0.3317806649 0.02118756042
50000000 0.3406476452 0.02092164838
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
