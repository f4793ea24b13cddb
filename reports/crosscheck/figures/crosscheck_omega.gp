# rodflow figure 'crosscheck_omega': data inline; render with gnuplot 5
$data0 << EOD
0.95 -0.03000612847 0.002726994434
2.95 -0.05086771423 0.003250083148
4.95 -0.07445221145 0.003802260861
EOD
$data1 << EOD
1.05 -0.02171104035 0.002614665092
3.05 -0.05120023152 0.002387755794
5.05 -0.08477745132 0.00387646791
EOD
set title "omega_paper (sqrt(g/d)) by slice: minimal_dem and LIGGGHTS, window t >= 22" noenhanced
set xlabel "z (d above the bottom bumps' centres)" noenhanced
set ylabel "omega_paper (sqrt(g/d))" noenhanced
set key outside right top box
set grid
plot $data0 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "minimal_dem" noenhanced, \
     $data1 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "LIGGGHTS 3.8" noenhanced
