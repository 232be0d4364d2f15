# Shared by fibnet's figures. Every data file is a fibnet table (README, "File formats"): tab-
# separated with a header row, so that every column is found by its name, column("poisson"),
# and a reordered or extended table plots the same.
set datafile separator "\t"
set datafile columnheaders
set encoding utf8
set style fill solid 0.85 border -1
set grid back lc rgb "#dddddd"
set key noautotitle
# Each script draws its figure twice, t = 1 the PNG (README) and t = 2 the SVG (vector), into
# out.png and out.svg:  do for [t = 1:2] { eval terminal(t, width, height, font size) ... }
terminal(t, w, h, fs) = t == 1 ? sprintf("set terminal pngcairo size %d,%d font 'Sans,%d'; set output '%s.png'", w, h, fs, out) \
                               : sprintf("set terminal svg size %d,%d font 'Sans,%d' dynamic; set output '%s.svg'", w, h, fs, out)
group_colour(i) = i == 0 ? 0x7f7f7f : i == 1 ? 0x4c9ed9 : 0x1f4e9c
group_rgb(i) = sprintf("#%06x", group_colour(i))
# groups = the groups' labels in order of G and groups_G their moduli (data/groups.txt; the
# Makefile passes both to every figure): group_index("LoAg") = 1, NaN for a label that is not one.
group_index(g) = (_gi = sum [_k = 1:words(groups)] (word(groups, _k) eq g ? _k : 0), _gi > 0 ? _gi - 1 : NaN)
g0 = word(groups, 1); g1 = word(groups, 2); g2 = word(groups, 3)  # (the paper's three, by G)
# @group_xtics: the x tics at 0, 1, ... named by the groups.
group_xtics = '_x = ""; do for [_k = 1:words(groups)] { _x = _x . (_k > 1 ? ", " : "") . sprintf("\"%s\" %d", word(groups, _k), _k - 1) }; eval "set xtics (" . _x . ")"' 
stars(p) = p != p ? "-" : p < 0.001 ? "***" : p < 0.01 ? "**" : p < 0.05 ? "*" : "n.s."  # (NaN: no test, '-')
# A filter: column c of the rows whose (string) column k is v, NaN elsewhere.
where(k, v, c) = strcol(k) eq v ? column(c) : NaN
# eval describe(STATS, VARIABLE, GROUP, FIELD) sets VALUE to fn-stats' per-group statistic.
describe(f, v, g, c) = sprintf("stats [*:*][*:*] '%s' index 'block describe' using (strcol('variable') eq '%s' && strcol('group') eq '%s' ? column('%s') : NaN) nooutput; VALUE = STATS_max", f, v, g, c)
# eval span(FILE, COLUMN) sets LO and HI to the column's range: axis ranges come from the data.
span(f, c) = sprintf("stats [*:*][*:*] '%s' using (column('%s')) nooutput; LO = STATS_min; HI = STATS_max", f, c)
# Fibre stretch: blue in compression, grey unstretched, red in tension.
set palette defined (0 "#1f3fbf", 0.5 "#b0b0b0", 1 "#d01010")
# The sweep's maps, full range (z = 0) and the low-G zoom G <= zoom (z = 1), over G in [G0, G1]:
# a sweep with no G below zoom draws its full range in both, and says so.
zoom_hi(z) = z == 0 || zoom <= G0 ? G1 : zoom
zoom_title(z) = z == 0 ? "full range" : zoom > G0 ? sprintf("G <= %g Pa", zoom) : sprintf("full range (no swept G below %g Pa)", zoom)
