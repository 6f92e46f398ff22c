set datafile separator ","
set style fill transparent solid 0.25 noborder
set xlabel "iteration"
set key outside bottom center horizontal
set ylabel "j_exact"
set title "SPMI variants on the chain from (0.2, 0.8): j_exact per iteration (mean, 95% band)"
set terminal pngcairo size 900,600 noenhanced
set output "j_exact.png"
plot "j_exact_spmi.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "j_exact_spmi.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#1f77b4" title "spmi (1 run)", \
     "j_exact_spmi_alt.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "j_exact_spmi_alt.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#d62728" title "spmi_alt (1 run)", \
     "j_exact_spmi_sup.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#2ca02c" notitle, \
     "j_exact_spmi_sup.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#2ca02c" title "spmi_sup (1 run)", \
     "j_exact_spi_smi.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#ff7f0e" notitle, \
     "j_exact_spi_smi.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#ff7f0e" title "spi_smi (1 run)", \
     "j_exact_smi_spi.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#9467bd" notitle, \
     "j_exact_smi_spi.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#9467bd" title "smi_spi (1 run)"
unset output
set terminal svg size 900,600 noenhanced
set output "j_exact.svg"
plot "j_exact_spmi.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "j_exact_spmi.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#1f77b4" title "spmi (1 run)", \
     "j_exact_spmi_alt.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "j_exact_spmi_alt.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#d62728" title "spmi_alt (1 run)", \
     "j_exact_spmi_sup.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#2ca02c" notitle, \
     "j_exact_spmi_sup.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#2ca02c" title "spmi_sup (1 run)", \
     "j_exact_spi_smi.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#ff7f0e" notitle, \
     "j_exact_spi_smi.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#ff7f0e" title "spi_smi (1 run)", \
     "j_exact_smi_spi.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#9467bd" notitle, \
     "j_exact_smi_spi.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#9467bd" title "smi_spi (1 run)"
unset output
