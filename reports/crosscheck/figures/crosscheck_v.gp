# rodflow figure 'crosscheck_v': data inline; render with gnuplot 5
$data0 << EOD
0.95 0.9357651197 0.005193220646
2.95 0.7169800566 0.0166207679
4.95 0.4142131854 0.02168736502
EOD
$data1 << EOD
1.05 0.944173684 0.008886843223
3.05 0.7434609646 0.02155175269
5.05 0.4320355522 0.01343466119
EOD
$data2 << EOD
0.85 0.9390401824
0.85 0.9426636351
0.85 0.9255915415
2.85 0.7187271585
2.85 0.7448547317
2.85 0.6873582796
4.85 0.4048473797
4.85 0.4555735563
4.85 0.3822186201
EOD
$data3 << EOD
1.15 0.9603012152
1.15 0.9296403743
1.15 0.9425794624
3.15 0.7733443807
3.15 0.7016181374
3.15 0.7554203758
5.15 0.4578696283
5.15 0.4127215816
5.15 0.4255154466
EOD
set title "v_x (sqrt(g d)) by slice: minimal_dem and LIGGGHTS, window t >= 26" noenhanced
set xlabel "z (d above the bottom bumps' centres)" noenhanced
set ylabel "v_x (sqrt(g d))" noenhanced
set key outside right top box
set grid
plot $data0 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "minimal_dem (mean)" noenhanced, \
     $data1 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "LIGGGHTS 3.8 (mean)" noenhanced, \
     $data2 using 1:2 with points pt 7 ps 0.8 title "minimal_dem realisations" noenhanced, \
     $data3 using 1:2 with points pt 7 ps 0.8 title "LIGGGHTS realisations" noenhanced
