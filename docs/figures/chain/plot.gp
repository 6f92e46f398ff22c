set datafile separator ","
set style fill transparent solid 0.25 noborder
set xlabel "iteration"
set key outside bottom center horizontal
set ylabel "j_exact"
set title "chain from (0.2, 0.8), 10 seeds: j_exact per iteration (mean, 95% band)"
set terminal pngcairo size 900,600 noenhanced
set output "j_exact.png"
plot "j_exact_REMPS__consistent_model.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "j_exact_REMPS__consistent_model.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REMPS, consistent model (10 runs)", \
     "j_exact_REMPS__published_combination.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "j_exact_REMPS__published_combination.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#d62728" title "REMPS, published combination (10 runs)", \
     "j_exact_G_PO_MDP.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#2ca02c" notitle, \
     "j_exact_G_PO_MDP.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#2ca02c" title "G(PO)MDP (10 runs)"
unset output
set terminal svg size 900,600 noenhanced
set output "j_exact.svg"
plot "j_exact_REMPS__consistent_model.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "j_exact_REMPS__consistent_model.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REMPS, consistent model (10 runs)", \
     "j_exact_REMPS__published_combination.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "j_exact_REMPS__published_combination.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#d62728" title "REMPS, published combination (10 runs)", \
     "j_exact_G_PO_MDP.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#2ca02c" notitle, \
     "j_exact_G_PO_MDP.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#2ca02c" title "G(PO)MDP (10 runs)"
unset output
set ylabel "theta_0"
set title "chain from (0.2, 0.8), 10 seeds: theta_0 per iteration (mean, 95% band)"
set terminal pngcairo size 900,600 noenhanced
set output "theta_0.png"
plot "theta_0_REMPS__consistent_model.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "theta_0_REMPS__consistent_model.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REMPS, consistent model (10 runs)", \
     "theta_0_REMPS__published_combination.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "theta_0_REMPS__published_combination.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#d62728" title "REMPS, published combination (10 runs)", \
     "theta_0_G_PO_MDP.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#2ca02c" notitle, \
     "theta_0_G_PO_MDP.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#2ca02c" title "G(PO)MDP (10 runs)"
unset output
set terminal svg size 900,600 noenhanced
set output "theta_0.svg"
plot "theta_0_REMPS__consistent_model.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "theta_0_REMPS__consistent_model.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REMPS, consistent model (10 runs)", \
     "theta_0_REMPS__published_combination.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "theta_0_REMPS__published_combination.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#d62728" title "REMPS, published combination (10 runs)", \
     "theta_0_G_PO_MDP.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#2ca02c" notitle, \
     "theta_0_G_PO_MDP.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#2ca02c" title "G(PO)MDP (10 runs)"
unset output
set ylabel "omega_0"
set title "chain from (0.2, 0.8), 10 seeds: omega_0 per iteration (mean, 95% band)"
set terminal pngcairo size 900,600 noenhanced
set output "omega_0.png"
plot "omega_0_REMPS__consistent_model.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "omega_0_REMPS__consistent_model.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REMPS, consistent model (10 runs)", \
     "omega_0_REMPS__published_combination.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "omega_0_REMPS__published_combination.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#d62728" title "REMPS, published combination (10 runs)", \
     "omega_0_G_PO_MDP.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#2ca02c" notitle, \
     "omega_0_G_PO_MDP.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#2ca02c" title "G(PO)MDP (10 runs)"
unset output
set terminal svg size 900,600 noenhanced
set output "omega_0.svg"
plot "omega_0_REMPS__consistent_model.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "omega_0_REMPS__consistent_model.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REMPS, consistent model (10 runs)", \
     "omega_0_REMPS__published_combination.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "omega_0_REMPS__published_combination.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#d62728" title "REMPS, published combination (10 runs)", \
     "omega_0_G_PO_MDP.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#2ca02c" notitle, \
     "omega_0_G_PO_MDP.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#2ca02c" title "G(PO)MDP (10 runs)"
unset output
