# rodflow figure 'crosscheck_theta_bar': data inline; render with gnuplot 5
$data0 << EOD
0.95 -16.68290039 0.8779029235
2.95 -17.67310634 1.057900251
4.95 -17.38838247 2.192815875
EOD
$data1 << EOD
1.05 -13.39738112 0.8385103295
3.05 -21.78791411 0.7035334694
5.05 -11.19617631 0.7750235833
EOD
set title "theta_bar (deg) by slice: minimal_dem and LIGGGHTS, window t >= 22" noenhanced
set xlabel "z (d above the bottom bumps' centres)" noenhanced
set ylabel "theta_bar (deg)" noenhanced
set key outside right top box
set grid
plot $data0 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "minimal_dem" noenhanced, \
     $data1 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "LIGGGHTS 3.8" noenhanced
