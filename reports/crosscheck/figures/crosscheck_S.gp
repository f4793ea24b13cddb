# rodflow figure 'crosscheck_S': data inline; render with gnuplot 5
$data0 << EOD
0.95 0.5103452017 0.007063741143
2.95 0.5745441279 0.005884153125
4.95 0.5560138426 0.00630516011
EOD
$data1 << EOD
1.05 0.6245345045 0.002619642279
3.05 0.4939823726 0.03136652786
5.05 0.5549959481 0.008002409801
EOD
set title "S by slice: minimal_dem and LIGGGHTS, window t >= 10" noenhanced
set xlabel "z (d above the bottom bumps' centres)" noenhanced
set ylabel "S" noenhanced
set key outside right top box
set grid
plot $data0 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "minimal_dem" noenhanced, \
     $data1 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "LIGGGHTS 3.8" noenhanced
