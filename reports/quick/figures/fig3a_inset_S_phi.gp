# rodflow figure 'fig3a_inset_S_phi': data inline; render with gnuplot 5
$data0 << EOD
1.8 0.5889779097 0.01011370256
2 0.6356587367 0.01705409847
2 0.5387729545 0.00188257622
2 0.4545512673 0.002111212934
3 0.6626271268 0.02539499743
EOD
$data1 << EOD
1.8 0.5205274038
2 0.5203076122
2 0.4934701426
2 0.4748429782
3 0.4237642577
EOD
set title "S (planar) and phi vs aspect ratio (paper Fig. 3a inset)" noenhanced
set xlabel "R" noenhanced
set ylabel "S, phi" noenhanced
set key outside right top box
set grid
plot $data0 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "S" noenhanced, \
     $data1 using 1:2 with points pt 7 ps 0.8 title "phi" noenhanced
