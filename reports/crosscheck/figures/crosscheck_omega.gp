# rodflow figure 'crosscheck_omega': data inline; render with gnuplot 5
$data0 << EOD
0.95 -0.03102162712 0.003657616687
2.95 -0.0524294567 0.002348477643
4.95 -0.08196703034 0.005031972119
EOD
$data1 << EOD
1.05 -0.02391226031 0.0046494263
3.05 -0.05174256657 0.00144038798
5.05 -0.08515866938 0.00313559
EOD
$data2 << EOD
0.85 -0.03592030633
0.85 -0.02386732354
0.85 -0.03327725148
2.85 -0.05267951197
2.85 -0.04824251498
2.85 -0.05636634314
4.85 -0.07204623043
4.85 -0.08839219206
4.85 -0.08546266853
EOD
$data3 << EOD
1.15 -0.01636143123
1.15 -0.03238769931
1.15 -0.0229876504
3.15 -0.05056392448
3.15 -0.05460834423
3.15 -0.050055431
5.15 -0.09098266622
5.15 -0.08426076369
5.15 -0.08023257823
EOD
set title "omega_paper (sqrt(g/d)) by slice: minimal_dem and LIGGGHTS, window t >= 26" noenhanced
set xlabel "z (d above the bottom bumps' centres)" noenhanced
set ylabel "omega_paper (sqrt(g/d))" noenhanced
set key outside right top box
set grid
plot $data0 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "minimal_dem (mean)" noenhanced, \
     $data1 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "LIGGGHTS 3.8 (mean)" noenhanced, \
     $data2 using 1:2 with points pt 7 ps 0.8 title "minimal_dem realisations" noenhanced, \
     $data3 using 1:2 with points pt 7 ps 0.8 title "LIGGGHTS realisations" noenhanced
