set datafile separator ","
set style fill transparent solid 0.25 noborder
set xlabel "iteration"
set key outside bottom center horizontal
set ylabel "reward_mean"
set title "car-setup task (technical track): reward_mean per iteration (mean, 95% band)"
set terminal pngcairo size 900,600 noenhanced
set output "reward_mean.png"
plot "reward_mean_REPS.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "reward_mean_REPS.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REPS (5 runs)", \
     "reward_mean_REMPS.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "reward_mean_REMPS.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#d62728" title "REMPS (5 runs)"
unset output
set terminal svg size 900,600 noenhanced
set output "reward_mean.svg"
plot "reward_mean_REPS.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "reward_mean_REPS.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REPS (5 runs)", \
     "reward_mean_REMPS.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "reward_mean_REMPS.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#d62728" title "REMPS (5 runs)"
unset output
set ylabel "return_mean"
set title "car-setup task (technical track): return_mean per iteration (mean, 95% band)"
set terminal pngcairo size 900,600 noenhanced
set output "return_mean.png"
plot "return_mean_REPS.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "return_mean_REPS.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REPS (5 runs)", \
     "return_mean_REMPS.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "return_mean_REMPS.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#d62728" title "REMPS (5 runs)"
unset output
set terminal svg size 900,600 noenhanced
set output "return_mean.svg"
plot "return_mean_REPS.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "return_mean_REPS.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REPS (5 runs)", \
     "return_mean_REMPS.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "return_mean_REMPS.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#d62728" title "REMPS (5 runs)"
unset output
set ylabel "omega_0"
set title "car-setup task (technical track): omega_0 per iteration (mean, 95% band)"
set terminal pngcairo size 900,600 noenhanced
set output "omega_0.png"
plot "omega_0_REPS.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "omega_0_REPS.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REPS (5 runs)", \
     "omega_0_REMPS.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "omega_0_REMPS.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#d62728" title "REMPS (5 runs)"
unset output
set terminal svg size 900,600 noenhanced
set output "omega_0.svg"
plot "omega_0_REPS.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "omega_0_REPS.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REPS (5 runs)", \
     "omega_0_REMPS.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "omega_0_REMPS.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#d62728" title "REMPS (5 runs)"
unset output
set ylabel "omega_2"
set title "car-setup task (technical track): omega_2 per iteration (mean, 95% band)"
set terminal pngcairo size 900,600 noenhanced
set output "omega_2.png"
plot "omega_2_REPS.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "omega_2_REPS.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REPS (5 runs)", \
     "omega_2_REMPS.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "omega_2_REMPS.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#d62728" title "REMPS (5 runs)"
unset output
set terminal svg size 900,600 noenhanced
set output "omega_2.svg"
plot "omega_2_REPS.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "omega_2_REPS.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REPS (5 runs)", \
     "omega_2_REMPS.csv" using 1:3:4 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "omega_2_REMPS.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#d62728" title "REMPS (5 runs)"
unset output
