set datafile separator ","
set style fill transparent solid 0.25 noborder
set xlabel "iteration"
set key outside bottom center horizontal
set ylabel "mean return per episode"
set title "cart-pole, exact model: mean return per episode (mean over runs, 95% band)"
set terminal pngcairo size 900,600 noenhanced
set output "return_mean.png"
plot "return_mean_REMPS.csv" using 2:4:5 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "return_mean_REMPS.csv" using 2:3 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REMPS (mean of 20 runs, 95% band)", \
     "return_mean_G_PO_MDP.csv" using 2:4:5 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "return_mean_G_PO_MDP.csv" using 2:3 skip 1 with lines lw 2 lc rgb "#d62728" title "G(PO)MDP (mean of 20 runs, 95% band)"
unset output
set terminal svg size 900,600 noenhanced
set output "return_mean.svg"
plot "return_mean_REMPS.csv" using 2:4:5 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "return_mean_REMPS.csv" using 2:3 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REMPS (mean of 20 runs, 95% band)", \
     "return_mean_G_PO_MDP.csv" using 2:4:5 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "return_mean_G_PO_MDP.csv" using 2:3 skip 1 with lines lw 2 lc rgb "#d62728" title "G(PO)MDP (mean of 20 runs, 95% band)"
unset output
set ylabel "mean episode length (steps)"
set title "cart-pole, exact model: mean episode length (steps) (mean over runs, 95% band)"
set terminal pngcairo size 900,600 noenhanced
set output "length_mean.png"
plot "length_mean_REMPS.csv" using 2:4:5 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "length_mean_REMPS.csv" using 2:3 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REMPS (mean of 20 runs, 95% band)", \
     "length_mean_G_PO_MDP.csv" using 2:4:5 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "length_mean_G_PO_MDP.csv" using 2:3 skip 1 with lines lw 2 lc rgb "#d62728" title "G(PO)MDP (mean of 20 runs, 95% band)"
unset output
set terminal svg size 900,600 noenhanced
set output "length_mean.svg"
plot "length_mean_REMPS.csv" using 2:4:5 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "length_mean_REMPS.csv" using 2:3 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REMPS (mean of 20 runs, 95% band)", \
     "length_mean_G_PO_MDP.csv" using 2:4:5 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "length_mean_G_PO_MDP.csv" using 2:3 skip 1 with lines lw 2 lc rgb "#d62728" title "G(PO)MDP (mean of 20 runs, 95% band)"
unset output
set ylabel "configuration omega_0"
set title "cart-pole, exact model: configuration omega_0 (mean over runs, 95% band)"
set terminal pngcairo size 900,600 noenhanced
set output "omega_0.png"
plot "omega_0_REMPS.csv" using 2:4:5 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "omega_0_REMPS.csv" using 2:3 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REMPS (mean of 20 runs, 95% band)", \
     "omega_0_G_PO_MDP.csv" using 2:4:5 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "omega_0_G_PO_MDP.csv" using 2:3 skip 1 with lines lw 2 lc rgb "#d62728" title "G(PO)MDP (mean of 20 runs, 95% band)"
unset output
set terminal svg size 900,600 noenhanced
set output "omega_0.svg"
plot "omega_0_REMPS.csv" using 2:4:5 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "omega_0_REMPS.csv" using 2:3 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REMPS (mean of 20 runs, 95% band)", \
     "omega_0_G_PO_MDP.csv" using 2:4:5 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "omega_0_G_PO_MDP.csv" using 2:3 skip 1 with lines lw 2 lc rgb "#d62728" title "G(PO)MDP (mean of 20 runs, 95% band)"
unset output
