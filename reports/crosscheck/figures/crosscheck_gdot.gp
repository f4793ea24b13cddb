# rodflow figure 'crosscheck_gdot': data inline; render with gnuplot 5
$data0 << EOD
0.95 0.09300732602 0.005557477889
2.95 0.151424362 0.007690775841
4.95 0.2421959741 0.004266430195
EOD
$data1 << EOD
1.05 0.07871853731 0.01152870352
3.05 0.1456121125 0.003737572638
5.05 0.2559418691 0.01184533449
EOD
$data2 << EOD
0.85 0.09685153602
0.85 0.08205343168
0.85 0.1001170103
2.85 0.1596157797
2.85 0.1360539201
2.85 0.1586033862
4.85 0.2343428217
4.85 0.2490127541
4.85 0.2432323465
EOD
$data3 << EOD
1.15 0.05754788064
1.15 0.09721496459
1.15 0.0813927667
3.15 0.1381390593
3.15 0.1491954891
3.15 0.1495017891
5.15 0.2656314637
5.15 0.2323749013
5.15 0.2698192421
EOD
set title "gdot (sqrt(g/d)) by slice: minimal_dem and LIGGGHTS, window t >= 26" noenhanced
set xlabel "z (d above the bottom bumps' centres)" noenhanced
set ylabel "gdot (sqrt(g/d))" noenhanced
set key outside right top box
set grid
plot $data0 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "minimal_dem (mean)" noenhanced, \
     $data1 using 1:2:3 with yerrorbars pt 7 ps 0.8 title "LIGGGHTS 3.8 (mean)" noenhanced, \
     $data2 using 1:2 with points pt 7 ps 0.8 title "minimal_dem realisations" noenhanced, \
     $data3 using 1:2 with points pt 7 ps 0.8 title "LIGGGHTS realisations" noenhanced
