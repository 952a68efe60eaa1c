// A constant-velocity Kalman filter for one axis (state: position, velocity), with white
// acceleration noise. Two of them, one per map axis, track an obstacle's centre.
#pragma once

namespace pp::obstacles {

struct CvFilter {
  double p = 0.0;                          // position (m)
  double v = 0.0;                          // velocity (m/s)
  double ppp = 0.0, ppv = 0.0, pvv = 0.0;  // covariance [[ppp, ppv], [ppv, pvv]]

  void init(double position, double position_var, double velocity_var) noexcept {
    p = position;
    v = 0.0;
    ppp = position_var;
    ppv = 0.0;
    pvv = velocity_var;
  }

  // accel_var: variance of the acceleration (m^2/s^4).
  void predict(double dt, double accel_var) noexcept {
    if (!(dt > 0.0)) return;
    p += v * dt;
    const double dt2 = dt * dt;
    const double npp = ppp + 2.0 * dt * ppv + dt2 * pvv + 0.25 * dt2 * dt2 * accel_var;
    const double npv = ppv + dt * pvv + 0.5 * dt2 * dt * accel_var;
    const double nvv = pvv + dt2 * accel_var;
    ppp = npp;
    ppv = npv;
    pvv = nvv;
  }

  void update(double z, double meas_var) noexcept {
    const double s = ppp + meas_var;
    const double kp = ppp / s, kv = ppv / s;
    const double y = z - p;
    p += kp * y;
    v += kv * y;
    const double npp = (1.0 - kp) * ppp;
    const double npv = (1.0 - kp) * ppv;
    const double nvv = pvv - kv * ppv;
    ppp = npp;
    ppv = npv;
    pvv = nvv;
  }
};

}  // namespace pp::obstacles
