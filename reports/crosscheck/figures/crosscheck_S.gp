# rodflow figure 'crosscheck_S': data inline; render with gnuplot 5
$data0 << EOD
0.95 0.6197612924 0.0108529908
2.95 0.6260915787 0.01061143895
4.95 0.6061304782 0.02084431757
EOD
$data1 << EOD
1.05 0.6661320296 0.00330669223
3.05 0.5891949718 0.01795130738
5.05 0.641824619 0.01369214139
EOD
set title "S by slice: minimal_dem and LIGGGHTS, window t >= 22" noenhanced
set xlabel "z (d above the bottom bumps' centres)" noenhanced
set ylabel "S" noenhanced
set key outside right top box
set grid
plot $data0 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "minimal_dem" noenhanced, \
     $data1 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "LIGGGHTS 3.8" noenhanced
