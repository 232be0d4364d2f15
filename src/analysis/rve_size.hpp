// make rve-size: the groups at every size, the trend in the fibre count, the calibration redone.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "table.hpp"

namespace fibnet {

std::string size_markdown(const Table& grid, const std::map<double, std::string>& group_names);  // a row per size and group
// make rve-size: per group (G) and variable (poisson, sigma_tot_11_Pa, nfm_share) of a grid over
// seed_density and G_Pa, the trend in the fibre count n fitted to the means, weighted by their
// standard errors (gsl_fit_wlinear), in two forms: "limit", y = a + b n^(-1/3), the boundary
// layer of an RVE whose surface-to-volume ratio falls as n^(-1/3), with a the large-RVE limit;
// "log", y = a + b ln n, a drift that has no limit. Block "fits": the coefficients, their
// standard errors, chi^2 per degree of freedom, and the change between the two largest sizes
// with its 95% half-width (converged: the change within it), and at the calibrated size (seed
// density `reference_density`, the study's own size) the mean and its half-width: how far the
// study's size sits from the limit a, in its between-network CI. Block "curves": each fit sampled
// over the sizes, for the figure.
Tables size_fit_tables(const Table& grid, const std::map<double, std::string>& group_names, double reference_density);
std::string size_fit_markdown(const Tables& fits);  // the fits block, a row per group and variable
// make rve-size: the calibration redone at each size of a grid over seed_density, prestretch
// and G_Pa: per size and prestretch the NoAg Poisson's ratio and the matrix groups' shares of
// sigma_11, the prestretch at which the NoAg ratio reaches `target` (linear between the
// bracketing grid values) and the shares there (Markdown).
std::string size_calibration_markdown(const Table& grid, const std::map<double, std::string>& group_names, double target);

}  // namespace fibnet
