# rodflow figure 'fig3a_inset_S_phi': data inline; render with gnuplot 5
set encoding utf8
set minussign
$data0 << EOD
1.5 0.5294531484 0.01932409164
EOD
$data1 << EOD
1.5 0.5703159155 0.01280913683
EOD
$data2 << EOD
1.5 0.5788302708 0.02386724404
EOD
$data3 << EOD
1.8 0.5902345518 0.02929144969
EOD
$data4 << EOD
1.8 0.6430959752 0.01583427925
EOD
$data5 << EOD
1.8 0.6263968537 0.01124468584
EOD
$data6 << EOD
2 0.7056581935 0.007700572195
EOD
$data7 << EOD
2 0.7212103191 0.01832899219
EOD
$data8 << EOD
2 0.6710310266 0.01674036857
EOD
$data9 << EOD
3 0.6415927138 0.02498450329
EOD
$data10 << EOD
3 0.638172818 0.04648825252
EOD
$data11 << EOD
3 0.7021964161 0.0394005342
EOD
$data12 << EOD
2 0.5387729545 0.00188257622
EOD
$data13 << EOD
2 0.4545512673 0.002111212934
EOD
$data14 << EOD
1 0.5213085526 0.001669861267
EOD
$data15 << EOD
1 0.5654695063 0.001777867411
EOD
$data16 << EOD
1 0.5572517762 0.002181028652
EOD
$data17 << EOD
1.5 0.5399211391 0.002164206409
EOD
$data18 << EOD
1.5 0.540052204 0.002837246977
EOD
$data19 << EOD
1.5 0.5455589941 0.001898333266
EOD
$data20 << EOD
1.8 0.523855296 0.002139646117
EOD
$data21 << EOD
1.8 0.5247267952 0.002062951184
EOD
$data22 << EOD
1.8 0.5318860067 0.001591872077
EOD
$data23 << EOD
2 0.5189944065 0.002735397825
EOD
$data24 << EOD
2 0.5207946893 0.001786875224
EOD
$data25 << EOD
2 0.519194066 0.001594026522
EOD
$data26 << EOD
3 0.4877628971 0.003483315692
EOD
$data27 << EOD
3 0.4885070086 0.004625652201
EOD
$data28 << EOD
3 0.428155088 0.006314494724
EOD
$data29 << EOD
2 0.4934701426 0.0006075168181
EOD
$data30 << EOD
2 0.4748429782 0.0001864423537
EOD
set multiplot title "Order parameter S and solid fraction φ against R (paper Fig. 3a inset)" enhanced
unset logscale
set autoscale
set xtics autofreq
set ytics autofreq
set lmargin at screen 0.1
set rmargin at screen 0.3715
set bmargin at screen 0.12
set tmargin at screen 0.9
unset title
set xlabel "aspect ratio R" enhanced
set ylabel "order parameter S (planar)" enhanced
unset key
set grid
set xrange [1.425:3.075]
set xtics 0.5
set yrange [0.4379822095:0.7560547951]
set ytics 0.05
plot $data0 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#D55E00" title "cs_R1.5 (R = 1.5)" noenhanced, \
     $data1 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#D55E00" notitle, \
     $data2 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#D55E00" notitle, \
     $data3 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#009E73" title "cs_R1.8 (R = 1.8)" noenhanced, \
     $data4 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#009E73" notitle, \
     $data5 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#009E73" notitle, \
     $data6 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#CC79A7" title "cs_R2 (R = 2)" noenhanced, \
     $data7 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#CC79A7" notitle, \
     $data8 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#CC79A7" notitle, \
     $data9 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#E69F00" title "cs_R3 (R = 3)" noenhanced, \
     $data10 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#E69F00" notitle, \
     $data11 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#E69F00" notitle, \
     $data12 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#56B4E9" title "liggghts_cs_R2 (R = 2)" noenhanced, \
     $data13 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#000000" title "liggghts_ss_R2 (R = 2)" noenhanced
unset logscale
set autoscale
set xtics autofreq
set ytics autofreq
set lmargin at screen 0.4615
set rmargin at screen 0.733
set bmargin at screen 0.12
set tmargin at screen 0.9
unset title
set xlabel "aspect ratio R" enhanced
set ylabel "solid fraction φ" enhanced
set key at screen 0.753000,0.900000 left top vertical maxrows 7 Left reverse samplen 2 spacing 1.1 noenhanced
set grid
set xrange [0.9:3.1]
set xtics 0.5
set yrange [0.4145702543:0.5745177127]
set ytics 0.02
plot $data14 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#0072B2" title "cs_R1 (R = 1)" noenhanced, \
     $data15 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#0072B2" notitle, \
     $data16 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#0072B2" notitle, \
     $data17 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#D55E00" title "cs_R1.5 (R = 1.5)" noenhanced, \
     $data18 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#D55E00" notitle, \
     $data19 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#D55E00" notitle, \
     $data20 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#009E73" title "cs_R1.8 (R = 1.8)" noenhanced, \
     $data21 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#009E73" notitle, \
     $data22 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#009E73" notitle, \
     $data23 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#CC79A7" title "cs_R2 (R = 2)" noenhanced, \
     $data24 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#CC79A7" notitle, \
     $data25 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#CC79A7" notitle, \
     $data26 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#E69F00" title "cs_R3 (R = 3)" noenhanced, \
     $data27 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#E69F00" notitle, \
     $data28 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#E69F00" notitle, \
     $data29 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#56B4E9" title "liggghts_cs_R2 (R = 2)" noenhanced, \
     $data30 using 1:2:3 with yerrorbars pt 7 ps 1.6 lw 2 lc rgb "#000000" title "liggghts_ss_R2 (R = 2)" noenhanced
unset multiplot
