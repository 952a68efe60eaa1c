// Range checks of LocalizationParams, so a bad configuration fails at start-up with a message.
#include "localization/localization_params.hpp"

#include <string>

namespace pp::localization {

namespace {
bool positive(double v) { return v > 0.0 && v == v; }
Error bad(const char* field, const char* allowed) {
  return Error{std::string("localization params: ") + field + " must be " + allowed};
}
}  // namespace

Result<LocalizationParams> validate_params(const LocalizationParams& p) {
  if (!(p.field_resolution >= 0.005 && p.field_resolution <= 0.2)) return bad("field_resolution", "in [0.005, 0.2] m");
  if (!(p.field_padding >= 0.0)) return bad("field_padding", ">= 0");
  if (!positive(p.field_band)) return bad("field_band", "> 0");
  if (!(p.free_clearance >= 0.0)) return bad("free_clearance", ">= 0");
  if (p.min_particles < 10) return bad("min_particles", ">= 10");
  if (p.max_particles < p.min_particles || p.max_particles > 200000) return bad("max_particles", "in [min_particles, 200000]");
  if (!(p.kld_epsilon > 0.0 && p.kld_epsilon < 1.0)) return bad("kld_epsilon", "in (0, 1)");
  if (!positive(p.kld_z)) return bad("kld_z", "> 0");
  if (!positive(p.kld_bin_xy)) return bad("kld_bin_xy", "> 0");
  if (!positive(p.kld_bin_theta)) return bad("kld_bin_theta", "> 0");
  if (p.min_filter_beams < 1 || p.filter_beams < p.min_filter_beams) return bad("filter_beams", ">= min_filter_beams >= 1");
  if (p.max_beam_evaluations < p.min_filter_beams * p.min_particles) return bad("max_beam_evaluations", ">= min_filter_beams * min_particles");
  if (!positive(p.sigma_hit_min) || p.sigma_hit_max < p.sigma_hit_min) return bad("sigma_hit_min/max", "0 < min <= max");
  if (!(p.z_hit > 0.0) || !(p.z_rand > 0.0)) return bad("z_hit/z_rand", "> 0");
  if (!positive(p.effective_beams)) return bad("effective_beams", "> 0");
  if (!(p.resample_neff_ratio > 0.0 && p.resample_neff_ratio <= 1.0)) return bad("resample_neff_ratio", "in (0, 1]");
  if (!(p.alpha_slow > 0.0 && p.alpha_fast > p.alpha_slow && p.alpha_fast <= 1.0)) return bad("alpha_slow/alpha_fast", "0 < slow < fast <= 1");
  if (!(p.max_injection >= 0.0 && p.max_injection <= 1.0)) return bad("max_injection", "in [0, 1]");
  if (p.refine_iterations < 0 || p.refine_iterations > 50) return bad("refine_iterations", "in [0, 50]");
  if (p.refine_beams < 3) return bad("refine_beams", ">= 3");
  if (!positive(p.agreement_distance)) return bad("agreement_distance", "> 0");
  if (!(p.agreement_lost < p.agreement_converged && p.agreement_converged <= 1.0)) return bad("agreement_lost/converged", "lost < converged <= 1");
  if (p.converge_count < 1 || p.suspect_count < 1 || p.lost_count < p.suspect_count)
    return bad("converge_count/suspect_count/lost_count", ">= 1, lost_count >= suspect_count");
  if (p.see_through_beams < 0) return bad("see_through_beams", ">= 0");
  if (!(p.see_through_margin >= 0.0)) return bad("see_through_margin", ">= 0");
  if (!(p.see_through_converged >= 0.0 && p.see_through_converged <= p.see_through_lost && p.see_through_lost <= 1.0))
    return bad("see_through_converged/lost", "0 <= converged <= lost <= 1");
  if (!positive(p.far_range)) return bad("far_range", "> 0");
  if (!(p.far_fraction_converged >= 0.0 && p.far_fraction_converged <= 1.0)) return bad("far_fraction_converged", "in [0, 1]");
  if (p.stuck_count < 1) return bad("stuck_count", ">= 1");
  if (p.min_valid_beams < 3) return bad("min_valid_beams", ">= 3");
  if (!(p.global_check_step >= p.field_resolution && p.global_check_step <= 2.0))
    return bad("global_check_step", "in [field_resolution, 2] m");
  if (p.global_check_headings < 4 || p.global_check_headings > 720) return bad("global_check_headings", "in [4, 720]");
  if (p.global_check_scans < 1) return bad("global_check_scans", ">= 1");
  if (p.global_check_beams < 4 || p.global_check_beams > 1000) return bad("global_check_beams", "in [4, 1000]");
  if (!positive(p.global_check_sigma)) return bad("global_check_sigma", "> 0");
  if (p.global_check_candidates < 1 || p.global_check_candidates > 64) return bad("global_check_candidates", "in [1, 64]");
  if (!positive(p.global_check_separation)) return bad("global_check_separation", "> 0");
  if (p.global_check_refine_beams < 10) return bad("global_check_refine_beams", ">= 10");
  if (!(p.global_check_agreement > 0.0 && p.global_check_agreement <= 1.0)) return bad("global_check_agreement", "in (0, 1]");
  if (!(p.global_check_margin >= 0.0 && p.global_check_margin < 1.0)) return bad("global_check_margin", "in [0, 1)");
  if (p.global_check_confirm < 1) return bad("global_check_confirm", ">= 1");
  return p;
}

}  // namespace pp::localization
