# rodflow figure 'crosscheck_theta_bar': data inline; render with gnuplot 5
$data0 << EOD
0.95 -13.22699239 0.4768032478
2.95 -18.41079645 1.325177047
4.95 -13.4946847 0.5696183444
EOD
$data1 << EOD
1.05 -13.02208102 0.4134273563
3.05 -21.72185194 2.159038669
5.05 -12.49897245 0.9839362489
EOD
$data2 << EOD
0.85 -13.60276047
0.85 -13.79813587
0.85 -12.28008083
2.85 -15.85621421
2.85 -20.29953242
2.85 -19.07664272
4.85 -12.40529371
4.85 -13.75073573
4.85 -14.32802467
EOD
$data3 << EOD
1.15 -12.2551561
1.15 -13.13789416
1.15 -13.67319281
3.15 -25.47486739
3.15 -17.99588478
3.15 -21.69480367
5.15 -10.96722021
5.15 -12.19494532
5.15 -14.33475181
EOD
set title "theta_bar (deg) by slice: minimal_dem and LIGGGHTS, window t >= 26" noenhanced
set xlabel "z (d above the bottom bumps' centres)" noenhanced
set ylabel "theta_bar (deg)" noenhanced
set key outside right top box
set grid
plot $data0 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "minimal_dem (mean)" noenhanced, \
     $data1 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "LIGGGHTS 3.8 (mean)" noenhanced, \
     $data2 using 1:2 with points pt 7 ps 0.8 title "minimal_dem realisations" noenhanced, \
     $data3 using 1:2 with points pt 7 ps 0.8 title "LIGGGHTS realisations" noenhanced
