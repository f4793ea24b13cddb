# rodflow figure 'crosscheck_v': data inline; render with gnuplot 5
$data0 << EOD
0.95 0.9370729989 0.003819421429
2.95 0.7196997297 0.01202843339
4.95 0.4260509271 0.01170372347
EOD
$data1 << EOD
1.05 0.9430152209 0.007099149787
3.05 0.74306568 0.01715112725
5.05 0.436973737 0.02118777888
EOD
set title "v_x (sqrt(g d)) by slice: minimal_dem and LIGGGHTS, window t >= 22" noenhanced
set xlabel "z (d above the bottom bumps' centres)" noenhanced
set ylabel "v_x (sqrt(g d))" noenhanced
set key outside right top box
set grid
plot $data0 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "minimal_dem" noenhanced, \
     $data1 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "LIGGGHTS 3.8" noenhanced
