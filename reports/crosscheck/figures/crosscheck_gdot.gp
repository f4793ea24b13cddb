# rodflow figure 'crosscheck_gdot': data inline; render with gnuplot 5
$data0 << EOD
0.95 0.06599819897 0.005630470566
2.95 0.1825219585 0.009483996331
4.95 0.2737980839 0.008548724984
EOD
$data1 << EOD
1.05 0.06707248709 0.003034112755
3.05 0.130638344 0.004715995758
5.05 0.2513710788 0.01108628396
EOD
set title "gdot (sqrt(g/d)) by slice: minimal_dem and LIGGGHTS, window t >= 10" noenhanced
set xlabel "z (d above the bottom bumps' centres)" noenhanced
set ylabel "gdot (sqrt(g/d))" noenhanced
set key outside right top box
set grid
plot $data0 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "minimal_dem" noenhanced, \
     $data1 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "LIGGGHTS 3.8" noenhanced
