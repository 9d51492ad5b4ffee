// A calibration over an ensemble of packings (calibration.seeds): one set of local parameters is
// tested on each seed's packing, and the calibration fits the ensemble's mean, so that the
// parameters describe the material rather than one packing; the standard deviation over the seeds
// is reported beside each target.
#pragma once
#include <cstdint>
#include <vector>

#include "calibration/measured.hpp"

namespace cdem {

// The mean of each quantity over the members, with its sample standard deviation (n - 1) in
// `spread` when there are two members or more. An optional quantity (D0.5, G_F) has a mean only
// when every member has it. Steps add up; the ensemble is quasi-static when every member is; it
// stopped past its peak when every member did, else for the first member's reason that was not.
Measured ensemble_mean(const std::vector<Measured>& members);

// The seeds of an ensemble of n packings from a case's specimen.seed: seed, seed + 1, ...
std::vector<std::uint64_t> ensemble_seeds(std::uint64_t first_seed, int count);

}  // namespace cdem
