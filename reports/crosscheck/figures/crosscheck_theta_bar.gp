# rodflow figure 'crosscheck_theta_bar': data inline; render with gnuplot 5
$data0 << EOD
0.95 -5.733142337 1.34383695
2.95 -13.94283327 0.9200377148
4.95 -8.758956124 1.076339416
EOD
$data1 << EOD
1.05 -10.06085045 0.2936529951
3.05 -33.46998566 1.394251232
5.05 -13.61656706 1.058666957
EOD
set title "theta_bar (deg) by slice: minimal_dem and LIGGGHTS, window t >= 10" noenhanced
set xlabel "z (d above the bottom bumps' centres)" noenhanced
set ylabel "theta_bar (deg)" noenhanced
set key outside right top box
set grid
plot $data0 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "minimal_dem" noenhanced, \
     $data1 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "LIGGGHTS 3.8" noenhanced
