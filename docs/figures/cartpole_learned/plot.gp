set datafile separator ","
set style fill transparent solid 0.25 noborder
set xlabel "iteration"
set key outside bottom center horizontal
set ylabel "return_mean"
set title "cart-pole, learned model: return_mean per iteration (mean, 95% band)"
set terminal pngcairo size 900,600 noenhanced
set output "return_mean.png"
plot "return_mean_REMPS.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "return_mean_REMPS.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REMPS (5 runs)", \
     "return_mean_G_PO_MDP.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "return_mean_G_PO_MDP.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#d62728" title "G(PO)MDP (5 runs)"
unset output
set terminal svg size 900,600 noenhanced
set output "return_mean.svg"
plot "return_mean_REMPS.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "return_mean_REMPS.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REMPS (5 runs)", \
     "return_mean_G_PO_MDP.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "return_mean_G_PO_MDP.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#d62728" title "G(PO)MDP (5 runs)"
unset output
set ylabel "length_mean"
set title "cart-pole, learned model: length_mean per iteration (mean, 95% band)"
set terminal pngcairo size 900,600 noenhanced
set output "length_mean.png"
plot "length_mean_REMPS.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "length_mean_REMPS.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REMPS (5 runs)", \
     "length_mean_G_PO_MDP.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "length_mean_G_PO_MDP.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#d62728" title "G(PO)MDP (5 runs)"
unset output
set terminal svg size 900,600 noenhanced
set output "length_mean.svg"
plot "length_mean_REMPS.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "length_mean_REMPS.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REMPS (5 runs)", \
     "length_mean_G_PO_MDP.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "length_mean_G_PO_MDP.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#d62728" title "G(PO)MDP (5 runs)"
unset output
set ylabel "omega_0"
set title "cart-pole, learned model: omega_0 per iteration (mean, 95% band)"
set terminal pngcairo size 900,600 noenhanced
set output "omega_0.png"
plot "omega_0_REMPS.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "omega_0_REMPS.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REMPS (5 runs)", \
     "omega_0_G_PO_MDP.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "omega_0_G_PO_MDP.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#d62728" title "G(PO)MDP (5 runs)"
unset output
set terminal svg size 900,600 noenhanced
set output "omega_0.svg"
plot "omega_0_REMPS.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "omega_0_REMPS.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REMPS (5 runs)", \
     "omega_0_G_PO_MDP.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "omega_0_G_PO_MDP.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#d62728" title "G(PO)MDP (5 runs)"
unset output
