# rodflow figure 'stiffness_cost': data inline; render with gnuplot 5
$data0 << EOD
25.06012148 0.03864413369
61.34739884 0.1315228908
184.7488807 0.1069935519
EOD
$data1 << EOD
25.06012148 6.584679144e-05
61.34739884 3.885256847e-05
184.7488807 0.008766916288
EOD
$data2 << EOD
25.06012148 0.02741288918
61.34739884 0.03059067151
184.7488807 0.1129615491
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
