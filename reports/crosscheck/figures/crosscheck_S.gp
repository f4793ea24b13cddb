# rodflow figure 'crosscheck_S': data inline; render with gnuplot 5
$data0 << EOD
0.95 0.6512820424 0.03104141963
2.95 0.6314438644 0.01421798589
4.95 0.6205109025 0.003712387082
EOD
$data1 << EOD
1.05 0.65162286 0.01296934152
3.05 0.6264168543 0.009257646286
5.05 0.6390486132 0.01887643907
EOD
$data2 << EOD
0.85 0.5976513832
0.85 0.7051810109
0.85 0.651013733
2.85 0.6481696728
2.85 0.6429967547
2.85 0.6031651658
4.85 0.614568547
4.85 0.6196269846
4.85 0.6273371758
EOD
$data3 << EOD
1.15 0.6437436326
1.15 0.6769645715
1.15 0.6341603759
3.15 0.6364959034
3.15 0.6079266189
3.15 0.6348280405
5.15 0.6635652436
5.15 0.6019274546
5.15 0.6516531414
EOD
set title "S by slice: minimal_dem and LIGGGHTS, window t >= 26" noenhanced
set xlabel "z (d above the bottom bumps' centres)" noenhanced
set ylabel "S" noenhanced
set key outside right top box
set grid
plot $data0 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "minimal_dem (mean)" noenhanced, \
     $data1 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "LIGGGHTS 3.8 (mean)" noenhanced, \
     $data2 using 1:2 with points pt 7 ps 0.8 title "minimal_dem realisations" noenhanced, \
     $data3 using 1:2 with points pt 7 ps 0.8 title "LIGGGHTS realisations" noenhanced
