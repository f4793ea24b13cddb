# rodflow figure 'fig3a_inset_S_phi': data inline; render with gnuplot 5
$data0 << EOD
1.8 0.6383491884 0.01284905907
2 0.686769767 0.01894257687
2 0.5387729545 0.00188257622
2 0.4545512673 0.002111212934
3 0.7222511256 0.03938446188
EOD
$data1 << EOD
1.8 0.5243186737
2 0.5194049276
2 0.4934701426
2 0.4748429782
3 0.4248512476
EOD
set title "S (planar) and phi vs aspect ratio (paper Fig. 3a inset)" noenhanced
set xlabel "R" noenhanced
set ylabel "S, phi" noenhanced
set key outside right top box
set grid
plot $data0 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "S" noenhanced, \
     $data1 using 1:2 with points pt 7 ps 0.8 title "phi" noenhanced
