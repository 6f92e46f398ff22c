set datafile separator ","
set style fill transparent solid 0.25 noborder
set xlabel "iteration"
set key outside bottom center horizontal
set ylabel "mean reward per transition"
set title "car-setup task (technical track): mean reward per transition (mean over runs, 95% band)"
set terminal pngcairo size 900,600 noenhanced
set output "reward_mean.png"
plot "reward_mean_REPS.csv" using 2:4:5 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "reward_mean_REPS.csv" using 2:3 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REPS (mean of 5 runs, 95% band)", \
     "reward_mean_REMPS.csv" using 2:4:5 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "reward_mean_REMPS.csv" using 2:3 skip 1 with lines lw 2 lc rgb "#d62728" title "REMPS (mean of 5 runs, 95% band)"
unset output
set terminal svg size 900,600 noenhanced
set output "reward_mean.svg"
plot "reward_mean_REPS.csv" using 2:4:5 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "reward_mean_REPS.csv" using 2:3 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REPS (mean of 5 runs, 95% band)", \
     "reward_mean_REMPS.csv" using 2:4:5 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "reward_mean_REMPS.csv" using 2:3 skip 1 with lines lw 2 lc rgb "#d62728" title "REMPS (mean of 5 runs, 95% band)"
unset output
set ylabel "mean return per episode"
set title "car-setup task (technical track): mean return per episode (mean over runs, 95% band)"
set terminal pngcairo size 900,600 noenhanced
set output "return_mean.png"
plot "return_mean_REPS.csv" using 2:4:5 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "return_mean_REPS.csv" using 2:3 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REPS (mean of 5 runs, 95% band)", \
     "return_mean_REMPS.csv" using 2:4:5 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "return_mean_REMPS.csv" using 2:3 skip 1 with lines lw 2 lc rgb "#d62728" title "REMPS (mean of 5 runs, 95% band)"
unset output
set terminal svg size 900,600 noenhanced
set output "return_mean.svg"
plot "return_mean_REPS.csv" using 2:4:5 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "return_mean_REPS.csv" using 2:3 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REPS (mean of 5 runs, 95% band)", \
     "return_mean_REMPS.csv" using 2:4:5 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "return_mean_REMPS.csv" using 2:3 skip 1 with lines lw 2 lc rgb "#d62728" title "REMPS (mean of 5 runs, 95% band)"
unset output
set ylabel "configuration omega_0"
set title "car-setup task (technical track): configuration omega_0 (mean over runs, 95% band)"
set terminal pngcairo size 900,600 noenhanced
set output "omega_0.png"
plot "omega_0_REPS.csv" using 2:4:5 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "omega_0_REPS.csv" using 2:3 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REPS (mean of 5 runs, 95% band)", \
     "omega_0_REMPS.csv" using 2:4:5 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "omega_0_REMPS.csv" using 2:3 skip 1 with lines lw 2 lc rgb "#d62728" title "REMPS (mean of 5 runs, 95% band)"
unset output
set terminal svg size 900,600 noenhanced
set output "omega_0.svg"
plot "omega_0_REPS.csv" using 2:4:5 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "omega_0_REPS.csv" using 2:3 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REPS (mean of 5 runs, 95% band)", \
     "omega_0_REMPS.csv" using 2:4:5 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "omega_0_REMPS.csv" using 2:3 skip 1 with lines lw 2 lc rgb "#d62728" title "REMPS (mean of 5 runs, 95% band)"
unset output
set ylabel "configuration omega_2"
set title "car-setup task (technical track): configuration omega_2 (mean over runs, 95% band)"
set terminal pngcairo size 900,600 noenhanced
set output "omega_2.png"
plot "omega_2_REPS.csv" using 2:4:5 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "omega_2_REPS.csv" using 2:3 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REPS (mean of 5 runs, 95% band)", \
     "omega_2_REMPS.csv" using 2:4:5 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "omega_2_REMPS.csv" using 2:3 skip 1 with lines lw 2 lc rgb "#d62728" title "REMPS (mean of 5 runs, 95% band)"
unset output
set terminal svg size 900,600 noenhanced
set output "omega_2.svg"
plot "omega_2_REPS.csv" using 2:4:5 skip 1 with filledcurves lc rgb "#1f77b4" notitle, \
     "omega_2_REPS.csv" using 2:3 skip 1 with lines lw 2 lc rgb "#1f77b4" title "REPS (mean of 5 runs, 95% band)", \
     "omega_2_REMPS.csv" using 2:4:5 skip 1 with filledcurves lc rgb "#d62728" notitle, \
     "omega_2_REMPS.csv" using 2:3 skip 1 with lines lw 2 lc rgb "#d62728" title "REMPS (mean of 5 runs, 95% band)"
unset output
