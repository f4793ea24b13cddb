# rodflow figure 'fig4_collapse_log': data inline; render with gnuplot 5
$data0 << EOD
0.1688941696 0.0697155567
0.1748449236 0.07735459182
0.104093166 0.05492941329
EOD
$data1 << EOD
0.1887049919 0.07073977155
0.1769706909 0.09648939972
0.1075607432 0.05319136476
EOD
$data2 << EOD
0.1213203014 0.05016360311
0.2229825187 0.09799680199
0.09765572437 0.05897386798
EOD
$data3 << EOD
0.1735160555 0.08792853254
0.1863671528 0.1106410198
EOD
$data4 << EOD
0.2338854018 0.1250680073
0.2129256567 0.1053053721
EOD
$data5 << EOD
0.2215370299 0.1087339687
0.1804721368 0.08351460317
EOD
$data6 << EOD
0.2245444975 0.1113824303
0.1548116749 0.08815634055
EOD
$data7 << EOD
0.2282615039 0.1036691483
0.1742281711 0.08836554186
EOD
$data8 << EOD
0.220464475 0.1142284475
0.2077236866 0.1103099168
EOD
$data9 << EOD
0.2422562502 0.1202221746
0.1679723178 0.07257657473
EOD
$data10 << EOD
0.1719526227 0.07490403571
0.2039869022 0.1188501215
EOD
$data11 << EOD
0.2343025606 0.1266086927
0.2016704451 0.1084408679
EOD
$data12 << EOD
0.2110775629 0.1003703359
0.176751622 0.09847758219
EOD
$data13 << EOD
0.2162204553 0.1065697622
0.1738160227 0.1074704729
EOD
$data14 << EOD
0.2476583072 0.1230057167
EOD
$data15 << EOD
0.2837067883 0.2375745622
0.1689038081 0.1018444293
EOD
$data16 << EOD
0.3356788639 0.1781805363
EOD
$data17 << EOD
0.3020624642 0.1748260386
EOD
$data18 << EOD
0.2889729757 0.128723666
EOD
$data19 << EOD
0.2301305461 0.1528700474
EOD
$data20 << EOD
0.2436158695 0.1303704957
EOD
$data21 << EOD
0.1763097934 0.07262533806
0.1639061423 0.07577013611
0.1071155791 0.04517037341
EOD
$data22 << EOD
0.1756025729 0.0681091167
0.1747985667 0.09501308965
0.09207821933 0.05163542778
EOD
$data23 << EOD
0.1402489405 0.0544630992
0.1586748862 0.07958212566
0.1176872214 0.0469204014
EOD
$data24 << EOD
0.1335208029 0.06632495771
0.1734733268 0.09704676393
0.1031138536 0.04935090911
EOD
$data25 << EOD
0.1557735255 0.05247438583
0.1775894282 0.10271026
0.1044275843 0.05076708556
EOD
$data26 << EOD
0.1453525428 0.06149561063
0.168273732 0.06726679903
0.1099286905 0.06188409731
EOD
$data27 << EOD
0.2763174062 0.1079861405
EOD
$data28 << EOD
0.3244905527 0.1207977764
EOD
$data29 << EOD
0.3054654423 0.1002815231
0.1717325269 0.08446630437
EOD
$data30 << EOD
0.3071661848 0.141586424
EOD
$data31 << EOD
0.2079228682 0.1604032696
EOD
$data32 << EOD
0.2408129809 0.1461775435
EOD
$data33 << EOD
0.1639371621 0.07957845458
0.191105702 0.09027978425
EOD
$data34 << EOD
0.1838666209 0.1073681749
EOD
$data35 << EOD
0.1630683554 0.07546673131
EOD
$data36 << EOD
0.1706871776 0.08587395478
0.2138428139 0.09703659552
EOD
$data37 << EOD
0.2033298071 0.09803827239
0.2084696966 0.1065031653
EOD
$data38 << EOD
0.24714125 0.1060187116
0.1784458909 0.07648166319
EOD
$data39 << EOD
0.1779741074 0.08263056994
0.4477197027 0.2381080249
0.5301144197 0.2211245359
EOD
$data40 << EOD
0.4080567746 0.2079407322
0.5852555613 0.2310545119
EOD
$data41 << EOD
0.4153922013 0.2115925129
0.4960848285 0.2663585909
EOD
$data42 << EOD
0.2052372858 0.118989266
0.2163165823 0.1029139616
EOD
$data43 << EOD
0.2371184176 0.1432134658
0.2441645693 0.1168279739
0.1561851858 0.08131085183
EOD
$data44 << EOD
0.259913305 0.1239500168
0.2307938591 0.1231082791
0.1781264416 0.09038823039
EOD
$data45 << EOD
0.260999911 0.1518986765
0.4592252714 0.2399362322
0.5344056069 0.3106628647
0.8144396706 0.4246454362
1.000509048 0.5393699489
1.147394875 0.5332671859
1.332723241 0.6101990828
1.476558714 0.6393239902
1.412587433 0.6722748086
1.469445805 0.6240567513
0.8924510761 0.6295667502
EOD
$data46 << EOD
0.1940395363 0.0846323408
0.4331452807 0.222258199
0.6151675153 0.3790616878
0.7709446575 0.4301728001
1.027020467 0.5296953799
1.287501632 0.6150497632
1.465969169 0.7168515187
1.435651354 0.6348521387
1.43239229 0.6893276313
1.116768386 0.5231344589
0.97550076 0.7821250788
EOD
$data47 << EOD
0.2210649807 0.1119652741
0.4082565206 0.1898039319
0.7120378476 0.4171221367
0.8434255969 0.4564087726
1.116012146 0.5586072966
1.272759571 0.5873715775
1.426674233 0.7305960749
1.46641823 0.6882410361
1.360906623 0.7401840645
1.139007038 0.5087767034
0.7472478875 0.6355294589
EOD
set title "|omega_paper/alpha| vs gdot, log-log (paper Fig. 4 inset)" noenhanced
set xlabel "gdot [sqrt(g/d)]" noenhanced
set ylabel "|omega_paper / alpha|" noenhanced
set key outside right top box
set grid
set logscale x
set logscale y
plot $data0 using 1:2 with points pt 7 ps 0.8 title "cs_R1.r1 (R = 1)" noenhanced, \
     $data1 using 1:2 with points pt 7 ps 0.8 title "cs_R1.r2 (R = 1)" noenhanced, \
     $data2 using 1:2 with points pt 7 ps 0.8 title "cs_R1.r3 (R = 1)" noenhanced, \
     $data3 using 1:2 with points pt 7 ps 0.8 title "cs_R1.2.r1 (R = 1.2)" noenhanced, \
     $data4 using 1:2 with points pt 7 ps 0.8 title "cs_R1.2.r2 (R = 1.2)" noenhanced, \
     $data5 using 1:2 with points pt 7 ps 0.8 title "cs_R1.2.r3 (R = 1.2)" noenhanced, \
     $data6 using 1:2 with points pt 7 ps 0.8 title "cs_R1.5.r1 (R = 1.5)" noenhanced, \
     $data7 using 1:2 with points pt 7 ps 0.8 title "cs_R1.5.r2 (R = 1.5)" noenhanced, \
     $data8 using 1:2 with points pt 7 ps 0.8 title "cs_R1.5.r3 (R = 1.5)" noenhanced, \
     $data9 using 1:2 with points pt 7 ps 0.8 title "cs_R1.8.r1 (R = 1.8)" noenhanced, \
     $data10 using 1:2 with points pt 7 ps 0.8 title "cs_R1.8.r2 (R = 1.8)" noenhanced, \
     $data11 using 1:2 with points pt 7 ps 0.8 title "cs_R1.8.r3 (R = 1.8)" noenhanced, \
     $data12 using 1:2 with points pt 7 ps 0.8 title "cs_R2.r1 (R = 2)" noenhanced, \
     $data13 using 1:2 with points pt 7 ps 0.8 title "cs_R2.r2 (R = 2)" noenhanced, \
     $data14 using 1:2 with points pt 7 ps 0.8 title "cs_R2.r3 (R = 2)" noenhanced, \
     $data15 using 1:2 with points pt 7 ps 0.8 title "cs_R3.r1 (R = 3)" noenhanced, \
     $data16 using 1:2 with points pt 7 ps 0.8 title "cs_R3.r2 (R = 3)" noenhanced, \
     $data17 using 1:2 with points pt 7 ps 0.8 title "cs_R3.r3 (R = 3)" noenhanced, \
     $data18 using 1:2 with points pt 7 ps 0.8 title "cs_R4.r1 (R = 4)" noenhanced, \
     $data19 using 1:2 with points pt 7 ps 0.8 title "cs_R4.r2 (R = 4)" noenhanced, \
     $data20 using 1:2 with points pt 7 ps 0.8 title "cs_R4.r3 (R = 4)" noenhanced, \
     $data21 using 1:2 with points pt 7 ps 0.8 title "cs_R1_mup0.1.r1 (R = 1)" noenhanced, \
     $data22 using 1:2 with points pt 7 ps 0.8 title "cs_R1_mup0.1.r2 (R = 1)" noenhanced, \
     $data23 using 1:2 with points pt 7 ps 0.8 title "cs_R1_mup0.1.r3 (R = 1)" noenhanced, \
     $data24 using 1:2 with points pt 7 ps 0.8 title "cs_R1_mup1.r1 (R = 1)" noenhanced, \
     $data25 using 1:2 with points pt 7 ps 0.8 title "cs_R1_mup1.r2 (R = 1)" noenhanced, \
     $data26 using 1:2 with points pt 7 ps 0.8 title "cs_R1_mup1.r3 (R = 1)" noenhanced, \
     $data27 using 1:2 with points pt 7 ps 0.8 title "cs_R2_mup0.1.r1 (R = 2)" noenhanced, \
     $data28 using 1:2 with points pt 7 ps 0.8 title "cs_R2_mup0.1.r2 (R = 2)" noenhanced, \
     $data29 using 1:2 with points pt 7 ps 0.8 title "cs_R2_mup0.1.r3 (R = 2)" noenhanced, \
     $data30 using 1:2 with points pt 7 ps 0.8 title "cs_R2_Ly5.r1 (R = 2)" noenhanced, \
     $data31 using 1:2 with points pt 7 ps 0.8 title "cs_R2_Ly5.r2 (R = 2)" noenhanced, \
     $data32 using 1:2 with points pt 7 ps 0.8 title "cs_R2_Ly5.r3 (R = 2)" noenhanced, \
     $data33 using 1:2 with points pt 7 ps 0.8 title "cs_R2_Ly15.r1 (R = 2)" noenhanced, \
     $data34 using 1:2 with points pt 7 ps 0.8 title "cs_R2_Ly15.r2 (R = 2)" noenhanced, \
     $data35 using 1:2 with points pt 7 ps 0.8 title "cs_R2_Ly15.r3 (R = 2)" noenhanced, \
     $data36 using 1:2 with points pt 7 ps 0.8 title "cs_R2_M2.4.r1 (R = 2)" noenhanced, \
     $data37 using 1:2 with points pt 7 ps 0.8 title "cs_R2_M2.4.r2 (R = 2)" noenhanced, \
     $data38 using 1:2 with points pt 7 ps 0.8 title "cs_R2_M2.4.r3 (R = 2)" noenhanced, \
     $data39 using 1:2 with points pt 7 ps 0.8 title "ss_R2.r1 (R = 2)" noenhanced, \
     $data40 using 1:2 with points pt 7 ps 0.8 title "ss_R2.r2 (R = 2)" noenhanced, \
     $data41 using 1:2 with points pt 7 ps 0.8 title "ss_R2.r3 (R = 2)" noenhanced, \
     $data42 using 1:2 with points pt 7 ps 0.8 title "ss_R2_nogravity.r1 (R = 2)" noenhanced, \
     $data43 using 1:2 with points pt 7 ps 0.8 title "ss_R2_nogravity.r2 (R = 2)" noenhanced, \
     $data44 using 1:2 with points pt 7 ps 0.8 title "ss_R2_nogravity.r3 (R = 2)" noenhanced, \
     $data45 using 1:2 with points pt 7 ps 0.8 title "ssh_R2.r1 (R = 2)" noenhanced, \
     $data46 using 1:2 with points pt 7 ps 0.8 title "ssh_R2.r2 (R = 2)" noenhanced, \
     $data47 using 1:2 with points pt 7 ps 0.8 title "ssh_R2.r3 (R = 2)" noenhanced, \
     0.5*x with lines dt 2 lw 2 title "gdot/2" noenhanced
