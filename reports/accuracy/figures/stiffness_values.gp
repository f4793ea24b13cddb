# rodflow figure 'stiffness_values': data inline; render with gnuplot 5
$data0 << EOD
50000 0.6489956053 0.01463645554
500000 0.5561168482 0.01630956396
5000000 0.5806461871 0.02148923963
50000000 0.687639739 0.01877263212
EOD
$data1 << EOD
50000 0.4992905466 0.001264157451
500000 0.4991858473 0.001009833103
5000000 0.5079916161 0.0008506669148
50000000 0.4992246999 0.001924084873
EOD
$data2 << EOD
50000 0.3161973563 0.02460098208
500000 0.3193751386 0.0433662519
5000000 0.4017460162 0.01919416958
50000000 0.2887844671 0.01567273181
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
