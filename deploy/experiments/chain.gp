# Figures of docs/results-chain.md; called by chain.sh with `data` and `figures` set.
set terminal pngcairo size 900,600 font "DejaVu Sans,11" noenhanced
set datafile separator ","
set key autotitle columnhead

# Fig. 5.2: the reward surface.
set output figures."/chain_surface.png"
set title "Chain: average reward J(θ, ω) (k = 0.5)"
set xlabel "θ (probability of a0)"; set ylabel "ω (probability of a failure)"
set view map; set pm3d map; set palette rgbformulae 33,13,10
set contour base; set cntrparam levels discrete 2.5,3,4,5,6,8,9.5; unset clabel
splot data."/surface.csv" using 1:2:3 with pm3d notitle
unset contour; unset pm3d; unset view

# Figs. 5.3/5.5: J, θ and ω per iteration, mean and 95% band over 10 seeds.
set style fill transparent solid 0.25 noborder
labels = "J(θ,ω) θ ω"
columns = "j_exact theta_0 omega_0"
do for [i=1:3] {
  c = word(columns, i)
  set output figures."/chain_".c.".png"
  set title "Chain from (θ, ω) = (0.2, 0.8): ".word(labels, i)." per iteration, 10 seeds (mean, 95% CI)"
  set xlabel "iteration"
  set ylabel word(labels, i)
  set key right center
  plot data."/remps_".c.".csv" using 1:3:4 with filledcurves lc rgb "#1f77b4" notitle, \
       "" using 1:2 with lines lw 2 lc rgb "#1f77b4" title "REMPS, consistent model (stationary)", \
       data."/published_".c.".csv" using 1:3:4 with filledcurves lc rgb "#2ca02c" notitle, \
       "" using 1:2 with lines lw 2 lc rgb "#2ca02c" title "REMPS, published combination (mis-specified)", \
       data."/gpomdp_".c.".csv" using 1:3:4 with filledcurves lc rgb "#d62728" notitle, \
       "" using 1:2 with lines lw 2 lc rgb "#d62728" title "G(PO)MDP"
}

# Fig. 5.4: one-step primal against projected J, and the final J, against ε.
set output figures."/chain_epsilon.png"
set title "Exact REMPS on the chain from (0.2, 0.8)"
set xlabel "ε"; set ylabel "average reward"; set logscale x
plot data."/epsilon_exact.csv" using 1:2 with linespoints lw 2 title "primal (first iteration)", \
     "" using 1:3 with linespoints lw 2 title "projected J (first iteration)", \
     "" using 1:4 with linespoints lw 2 title "J after 100 iterations"
unset logscale x

# Fig. 5.6: the SPMI family.
set output figures."/chain_spmi.png"
set title "SPMI variants on the chain from (0.2, 0.8)"
set xlabel "iteration"; set ylabel "J(θ, ω)"; set logscale x
plot for [v in "spmi spmi_alt spmi_sup spi_smi smi_spi"] data."/".v.".csv" using ($1+1):2 with lines lw 2 title v
