# rodflow figure 'stiffness_cost': data inline; render with gnuplot 5
$data0 << EOD
16.2898948 0.000391095591
38.74565624 0.05175034046
EOD
$data1 << EOD
16.2898948 0.005690084988
38.74565624 0.005824159001
105.6456767 0.005697514424
EOD
$data2 << EOD
16.2898948 0.03318693163
38.74565624 0.02053921664
105.6456767 0.08170460283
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
