set datafile separator ","
set style fill transparent solid 0.25 noborder
set xlabel "iteration"
set key outside bottom center horizontal
set ylabel "reward_mean"
set title "car-setup task: remedies (technical track): reward_mean per iteration (mean, 95% band)"
set terminal pngcairo size 900,600 noenhanced
set output "reward_mean.png"
plot "reward_mean_REPS__omega_0_5.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "reward_mean_REPS__omega_0_5.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REPS, omega 0.5 (5 runs)", \
     "reward_mean_REPS__omega_0.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "reward_mean_REPS__omega_0.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#d62728" title "REPS, omega 0 (5 runs)", \
     "reward_mean_REMPS.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#2ca02c" notitle, \
     "reward_mean_REMPS.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#2ca02c" title "REMPS (5 runs)", \
     "reward_mean_REMPS__trust_region.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#ff7f0e" notitle, \
     "reward_mean_REMPS__trust_region.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#ff7f0e" title "REMPS, trust region (5 runs)", \
     "reward_mean_REMPS__bias_corrected.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#9467bd" notitle, \
     "reward_mean_REMPS__bias_corrected.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#9467bd" title "REMPS, bias-corrected (5 runs)"
unset output
set terminal svg size 900,600 noenhanced
set output "reward_mean.svg"
plot "reward_mean_REPS__omega_0_5.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "reward_mean_REPS__omega_0_5.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REPS, omega 0.5 (5 runs)", \
     "reward_mean_REPS__omega_0.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "reward_mean_REPS__omega_0.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#d62728" title "REPS, omega 0 (5 runs)", \
     "reward_mean_REMPS.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#2ca02c" notitle, \
     "reward_mean_REMPS.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#2ca02c" title "REMPS (5 runs)", \
     "reward_mean_REMPS__trust_region.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#ff7f0e" notitle, \
     "reward_mean_REMPS__trust_region.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#ff7f0e" title "REMPS, trust region (5 runs)", \
     "reward_mean_REMPS__bias_corrected.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#9467bd" notitle, \
     "reward_mean_REMPS__bias_corrected.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#9467bd" title "REMPS, bias-corrected (5 runs)"
unset output
