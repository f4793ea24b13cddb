# rodflow figure 'crosscheck_omega': data inline; render with gnuplot 5
$data0 << EOD
0.95 -0.02674677313 0.0026315714
2.95 -0.09023367906 0.004830107826
4.95 -0.09713689217 0.005539329434
EOD
$data1 << EOD
1.05 -0.01763909616 0.001531105983
3.05 -0.06228449503 0.003360933873
5.05 -0.1044334098 0.003828547984
EOD
set title "omega_paper (sqrt(g/d)) by slice: minimal_dem and LIGGGHTS, window t >= 10" noenhanced
set xlabel "z (d above the bottom bumps' centres)" noenhanced
set ylabel "omega_paper (sqrt(g/d))" noenhanced
set key outside right top box
set grid
plot $data0 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "minimal_dem" noenhanced, \
     $data1 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "LIGGGHTS 3.8" noenhanced
