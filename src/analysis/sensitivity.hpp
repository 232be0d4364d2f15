// make sensitivity: what would reconcile the matrix's shares of sigma_11 with the paper's, in the
// model's own terms (doc/model.md 3, "Dimensionless groups").
//
// E_f, A, s and G enter the equilibrium only through G* = G s^2 / (E_f A) (the matrix's shear
// modulus in the network's stress unit; s^2 = A L / phi, so G* = G L / (E_f phi) and the fibre
// radius cancels), beside B, nu_m, lambda_1 and the network's geometry. Every dimensionless result
// (stretches, Poisson's ratio, J, fibre stretch, the matrix's share) is a function of those; the
// stresses in Pa are E_f A / s^2 = E_f phi / L times a function of them. So E_f x k and G / k are
// the same computation (their stresses differ by the factor k), and a scan of E_f is a scan of G*.
// The reports:
//  - the G* scan (from runs scanning E_f): per value of G* / G*_as-read, the shares, what
//    reconciling costs (LoAg and HiAg Poisson's ratio and J, sigma_11^tot if E_f or if G carries
//    the change); NoAg is left out: G = 0 whatever G* is;
//  - the other scans (B, prestretch, seed density): the NoAg Poisson's ratio and the shares;
//  - readings of the paper that change a quantity it states (data/readings.txt), a row each,
//    with what each changes in the model's groups and what it gives;
//  - the calibration under each strain measure of Poisson's ratio: the prestretch at which the
//    NoAg ratio is the paper's ~3, and the shares there.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "markdown.hpp"
#include "paper_tables.hpp"
#include "values.hpp"

namespace fibnet {

// data/readings.txt: a reading of the paper, the values it gives the tools' parameters; the
// first is this project's own (the study's data/model.txt and data/groups.txt).
struct Reading {
  std::string name;
  double E_f, B, radius_nm, side_um, G_lo, G_hi;  // Pa, -, nm, um (0: from phi), Pa, Pa (LoAg, HiAg; NoAg is G = 0)
};
std::vector<Reading> read_readings(const std::string& path);

// The G* scan: grid = fn-stats --grid G_Pa,E_f_Pa; as_read = the reading G* is measured against.
std::string gamma_scan_markdown(const Values& paper, const Reading& as_read, const Table& grid);
// A scan of another parameter: grid = fn-stats --grid G_Pa,COLUMN.
std::string scan_markdown(const Values& paper, const std::map<std::string, double>& group_G, const std::string& column, const Table& grid);
// grid = fn-stats --grid E_f_Pa,B,fibre_radius_nm,side_given_um,G_Pa over every reading's runs.
std::string readings_markdown(const Values& paper, const std::vector<Reading>& readings, const Table& grid);
// grid = the prestretch scan (fn-stats --grid G_Pa,prestretch with poisson, poisson_log,
// poisson_green and nfm_share).
std::string strain_measures_markdown(const Values& paper, const std::map<std::string, double>& group_G, const Table& grid);

}  // namespace fibnet
