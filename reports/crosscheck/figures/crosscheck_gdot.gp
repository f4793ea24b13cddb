# rodflow figure 'crosscheck_gdot': data inline; render with gnuplot 5
$data0 << EOD
0.95 0.08626751078 0.004008380686
2.95 0.1431875529 0.005194857187
4.95 0.2402670021 0.01192752466
EOD
$data1 << EOD
1.05 0.0717726176 0.008741188393
3.05 0.1309077391 0.00347094205
5.05 0.2512733785 0.01015178563
EOD
set title "gdot (sqrt(g/d)) by slice: minimal_dem and LIGGGHTS, window t >= 22" noenhanced
set xlabel "z (d above the bottom bumps' centres)" noenhanced
set ylabel "gdot (sqrt(g/d))" noenhanced
set key outside right top box
set grid
plot $data0 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "minimal_dem" noenhanced, \
     $data1 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "LIGGGHTS 3.8" noenhanced
