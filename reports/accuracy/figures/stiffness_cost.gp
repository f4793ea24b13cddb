# rodflow figure 'stiffness_cost': data inline; render with gnuplot 5
$data0 << EOD
EOD
$data1 << EOD
EOD
$data2 << EOD
EOD
set title "Departure from the stiffest run against cost" noenhanced
set xlabel "wall seconds" noenhanced
set ylabel "|value - value(kn = 5e+07)|" noenhanced
set key outside right top box
set grid
set logscale x
set logscale y
plot $data0 using 1:2 with linespoints pt 7 ps 0.8 title "S" noenhanced, \
     $data1 using 1:2 with linespoints pt 7 ps 0.8 title "phi" noenhanced, \
     $data2 using 1:2 with linespoints pt 7 ps 0.8 title "k" noenhanced
