# rodflow figure 'stiffness_cost': data inline; render with gnuplot 5
$data0 << EOD
17.1861389 0.01619084551
44.55507937 0.07404486765
148.6195266 0.05786139418
EOD
$data1 << EOD
17.1861389 0.009923780105
44.55507937 0.006977104605
148.6195266 0.003818484327
EOD
$data2 << EOD
17.1861389 0.00293668949
44.55507937 0.002942053231
148.6195266 0.008866980251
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
