#pragma once
// Heading autopilot designed analytically from the first-order Nomoto model
//   psi/delta = K / (s (1 + T s))
// the paper's way: the closed loop is made equal to the second-order prototype
//   wn^2 / (s^2 + 2 zeta wn s + wn^2)
// sized from the requirements. Controller C(s) = Kc (1 + T s) / (s + a): its zero cancels
// the Nomoto pole, so L = C P = K Kc / (s (s + a)) and the closed loop is the prototype
// exactly, with wn^2 = K Kc and 2 zeta wn = a. The plant's integrator gives zero
// steady-state error to a heading step; zero overshoot means zeta = 1.

namespace helmsman::control {

struct NomotoModel {
  double k_per_s = 0.674;  // K, (rad/s) of yaw rate per rad of steering (libs/vessel fit)
  double t_s = 6.01;       // T, yaw time constant (libs/vessel fit at 20 rev/s surge)
};

struct AutopilotRequirements {
  double settling_time_s = 5.0;  // 1 % settling, Ts = 4.6 / (zeta wn)
  double max_overshoot = 0.0;    // fraction of the step, [0, 1); 0 gives zeta = 1
};

struct AutopilotDesign {
  double kc_per_s = 0.0;         // Kc, controller gain (DC gain of C is Kc / a)
  double a_radps = 0.0;          // controller pole
  double zero_radps = 0.0;       // controller zero, 1 / T
  double zeta = 0.0;             // closed-loop damping ratio
  double wn_radps = 0.0;         // closed-loop natural frequency
  double rise_time_s = 0.0;      // 1.8 / wn
  double settling_time_s = 0.0;  // 4.6 / (zeta wn)
  double overshoot = 0.0;        // prototype step overshoot, fraction
};

// Throws std::invalid_argument for K, T or Ts not positive or overshoot outside [0, 1).
AutopilotDesign design_heading_autopilot(const NomotoModel& plant,
                                         const AutopilotRequirements& req);
// What a given (Kc, a) means in this structure on this plant (zeta, wn, overshoot).
AutopilotDesign analyse_heading_autopilot(const NomotoModel& plant, double kc_per_s,
                                          double a_radps);
// Damping ratio for a prototype overshoot Mp: -ln(Mp) / sqrt(pi^2 + ln^2(Mp)); 1 for Mp = 0.
double damping_for_overshoot(double overshoot);
double overshoot_for_damping(double zeta);

struct HeadingAutopilotParams {
  AutopilotDesign design;
  double max_steering_rad = 0.8;      // saturation of the steering command
  double integral_gain_per_s2 = 0.0;  // optional integral on heading error (constant yaw
                                      // disturbance); rad steering per rad s of error
  double max_integral_rad = 0.2;      // integral share of the steering, clamped
  bool yaw_rate_feedforward = true;   // add r_ref / K (steady turn steering)
  double nomoto_k_per_s = 0.674;      // K used by the feedforward
};

// C(s) discretised by Tustin at the step passed in; saturation with anti-windup: the lead
// filter's memory holds its share of the output actually applied (so it cannot wind up),
// and the integral stops integrating while the output is saturated in its direction.
class HeadingAutopilot {
 public:
  explicit HeadingAutopilot(const HeadingAutopilotParams& p);
  // Steering (rad, > 0 turns the bow to starboard) for a heading error psi_ref - psi.
  double update(double heading_error_rad, double yaw_rate_ref_radps, double dt_s);
  void reset();
  bool saturated() const { return saturated_; }
  double integral_rad() const { return integral_; }
  const HeadingAutopilotParams& params() const { return p_; }

 private:
  HeadingAutopilotParams p_;
  double prev_error_ = 0.0;
  double prev_lead_ = 0.0;
  double integral_ = 0.0;
  bool primed_ = false;
  bool saturated_ = false;
};

}  // namespace helmsman::control
