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

# Figs. 5.3/5.5 (J, θ, ω per iteration) and 5.6 (SPMI) are drawn by `remps plot`
# (chain.sh).
set style fill transparent solid 0.25 noborder

# Fig. 5.4: one-step primal against projected J, and the final J, against ε.
set output figures."/chain_epsilon.png"
set title "Exact REMPS on the chain from (0.2, 0.8)"
set xlabel "ε"; set ylabel "average reward"; set logscale x
plot data."/epsilon_exact.csv" using 1:2 with linespoints lw 2 title "primal (first iteration)", \
     "" using 1:3 with linespoints lw 2 title "projected J (first iteration)", \
     "" using 1:4 with linespoints lw 2 title "J after 100 iterations"
unset logscale x
