# rodflow figure 'crosscheck_v': data inline; render with gnuplot 5
$data0 << EOD
0.95 0.9574903863 0.004304482871
2.95 0.7080398764 0.009734580105
4.95 0.3510144423 0.01384266245
EOD
$data1 << EOD
1.05 0.957845105 0.002307380609
3.05 0.7724225303 0.008433250805
5.05 0.4792140755 0.01519107372
EOD
set title "v_x (sqrt(g d)) by slice: minimal_dem and LIGGGHTS, window t >= 10" noenhanced
set xlabel "z (d above the bottom bumps' centres)" noenhanced
set ylabel "v_x (sqrt(g d))" noenhanced
set key outside right top box
set grid
plot $data0 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "minimal_dem" noenhanced, \
     $data1 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "LIGGGHTS 3.8" noenhanced
