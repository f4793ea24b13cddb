# rodflow figure 'fig3a_inset_S_phi': data inline; render with gnuplot 5
$data0 << EOD
1.8 0.6504325154 0.01246651593
2 0.7339920898 0.007609467163
2 0.5387729545 0.00188257622
2 0.4545512673 0.002111212934
3 0.8015401382 0.03446686185
EOD
$data1 << EOD
1.8 0.5310406659
2 0.5189786565
2 0.4934701426
2 0.4748429782
3 0.418486569
EOD
set title "S (planar) and phi vs aspect ratio (paper Fig. 3a inset)" noenhanced
set xlabel "R" noenhanced
set ylabel "S, phi" noenhanced
set key outside right top box
set grid
plot $data0 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "S" noenhanced, \
     $data1 using 1:2 with points pt 7 ps 0.8 title "phi" noenhanced
