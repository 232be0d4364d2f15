# Shared style for fibnet's figures. Each script loops over the two outputs: t = 1 PNG (README),
# t = 2 SVG (vector), calling  terminal(t, width, height)  first.
set encoding utf8
set style fill solid 0.85 border -1
set grid back lc rgb "#dddddd"
set key noautotitle
group_colour(i) = i == 0 ? 0x7f7f7f : i == 1 ? 0x4c9ed9 : 0x1f4e9c
group_index(g) = g eq "NoAg" ? 0 : g eq "LoAg" ? 1 : g eq "HiAg" ? 2 : NaN
stars(p) = p < 0.001 ? "***" : p < 0.01 ? "**" : p < 0.05 ? "*" : "n.s."
# Fibre stretch: blue in compression, grey unstretched, red in tension.
set palette defined (0 "#1f3fbf", 0.5 "#b0b0b0", 1 "#d01010")
