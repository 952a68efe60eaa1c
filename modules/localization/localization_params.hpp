// Tuning of the localizer. Defaults are the values of config/picopilot.yaml; the configuration
// reader declares each key's range (modules/app/config_sections.cpp).
#pragma once

#include <cstdint>

#include "core/geometry.hpp"
#include "core/result.hpp"

namespace pp::localization {

struct LocalizationParams {
  // Likelihood field (precomputed once from the map).
  double field_resolution = 0.02;  // m per cell
  double field_padding = 1.0;      // m of field around the map bounds
  double field_band = 0.6;         // m: exact point-to-segment distances within this band
  double free_clearance = 0.10;    // m: free space for sampling keeps this far from static walls

  // Particle filter.
  int min_particles = 300;
  int max_particles = 5000;
  double kld_epsilon = 0.05;          // KLD bound on the sample-based approximation error
  double kld_z = 2.33;                // upper 1 - delta quantile of N(0,1) (delta = 0.01)
  double kld_bin_xy = 0.10;           // m
  double kld_bin_theta = 0.1745;      // rad (10 deg)
  int filter_beams = 80;              // beams per particle at most
  int min_filter_beams = 30;          // beams per particle at least
  int max_beam_evaluations = 150000;  // particles x beams per update at most (time bound)
  double sigma_hit_min = 0.05;        // m: sensor model std once converged
  double sigma_hit_max = 0.20;        // m: sensor model std while the cloud is wide (annealing)
  double sigma_spread_gain = 0.5;     // sigma = clamp(gain * spread_xy, min, max)
  double z_hit = 0.95;
  double z_rand = 0.05;
  double effective_beams = 10.0;     // beams are correlated: the scan counts as this many independent ones
  double resample_neff_ratio = 0.5;  // resample when Neff < ratio * particles

  // Omnidirectional motion model: std of the sampled robot-frame delta.
  double alpha_xx = 0.10;      // m of x (y) error per m of x (y) motion
  double alpha_xy = 0.05;      // m of x (y) error per m of y (x) motion
  double alpha_xt = 0.02;      // m of x, y error per rad of rotation
  double alpha_tt = 0.10;      // rad per rad
  double alpha_tx = 0.05;      // rad per m
  double jitter_xy = 0.01;     // m added per update while not converged (keeps diversity)
  double jitter_theta = 0.01;  // rad, likewise

  // Augmented MCL recovery.
  double alpha_slow = 0.002;
  double alpha_fast = 0.1;
  double max_injection = 0.3;  // fraction of particles injected per resampling at most

  // When to run the filter once converged.
  double update_min_translation = 0.02;  // m
  double update_min_rotation = 0.0349;   // rad (2 deg)

  // Refinement (scan-to-map Gauss-Newton on exact distances to the map segments).
  int refine_beams = 1000;  // valid beams used at most (evenly spread)
  int refine_iterations = 8;
  double refine_outlier_start = 0.30;  // m: residual beyond which a beam is ignored (first iteration)
  double refine_outlier_end = 0.10;    // m: likewise, last iterations
  double refine_huber = 0.02;          // m
  double refine_max_correction = 0.5;  // m: a refinement moving further is rejected

  // Convergence judgement.
  double agreement_distance = 0.05;        // m: a beam agrees when its end is this close to the map
  double agreement_converged = 0.60;       // fraction of valid beams needed to converge
  double agreement_lost = 0.40;            // fraction below which a converged track counts as lost
  double converged_spread_xy = 0.10;       // m
  double converged_spread_theta = 0.0873;  // rad (5 deg)
  double consistency_xy = 0.20;            // m: refined pose vs. filter mode
  double consistency_theta = 0.10;         // rad
  int converge_count = 5;                  // consecutive good scans to declare converged
  int suspect_count = 3;                   // consecutive bad scans that drop the converged flag
  int lost_count = 10;                     // consecutive bad scans to give the track up (global search)
  int min_valid_beams = 30;                // fewer valid beams: the scan is not used
  // Negative information: at the right pose no beam passes through a static wall.
  int see_through_beams = 100;           // beams checked per scan
  double see_through_margin = 0.05;      // m short of the beam's end where the check stops
  double see_through_converged = 0.03;   // fraction allowed to converge
  double see_through_lost = 0.15;        // fraction that counts as a bad scan when converged
  double far_range = 1.0;                // m
  double far_fraction_converged = 0.10;  // valid beams longer than far_range needed to converge
  int stuck_count = 30;                  // scans a tight cloud may fail the convergence gate before a global restart
  double stuck_search_radius =
      0.30;  // m: a stuck start-up cloud first looks this far round itself (0: straight to global)

  // Global check of a converged hypothesis (global_check.hpp): a coarse sweep over the whole map,
  // a slice per scan; a distinct pose whose refined agreement beats the track's by the margin on
  // global_check_confirm consecutive scans takes over (the filter restarts around it).
  bool global_check = true;
  double global_check_step = 0.25;       // m between lattice positions
  int global_check_headings = 60;        // headings per position (6 deg apart)
  int global_check_scans = 30;           // scans per sweep (one second at 30 Hz)
  int global_check_beams = 24;           // beams scored per pose
  double global_check_sigma = 0.25;      // m: std of the sweep's Gaussian agreement
  int global_check_candidates = 8;       // distinct poses kept per sweep
  double global_check_separation = 0.5;  // m: candidates closer than this (and 0.35 rad) are one
  int global_check_refine_beams = 200;   // beams for refining and comparing candidates
  double global_check_agreement = 0.85;  // agreement a challenger needs at least (a near box fits many corners)
  double global_check_margin = 0.15;     // agreement a challenger must beat the track's by
  int global_check_confirm = 10;         // consecutive scans it must do so

  Pose2 laser_offset{};  // laser pose in the robot frame (PICO: at the base centre)
  // Beams ending this far beyond a tracked dynamic object's half-diagonal are that object, not the
  // map: the localization node masks them (obstacles/dynamic_mask.hpp).
  double mask_margin = 0.10;  // m
  uint64_t seed = 1;
};

}  // namespace pp::localization
