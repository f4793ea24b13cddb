# rodflow figure 'stiffness_cost': data inline; render with gnuplot 5
$data0 << EOD
30.10261542 0.08202172288
83.60342346 0.07413845853
244.9147451 0.02182294141
EOD
$data1 << EOD
30.10261542 0.01048800604
83.60342346 7.657638604e-05
244.9147451 0.0070855176
EOD
$data2 << EOD
30.10261542 0.003891789754
83.60342346 0.06000776619
244.9147451 0.0182806825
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
