#pragma once
/// \file umberger2003_metabolics.hpp
/// Smooth version of the muscle energy model of B. R. Umberger, K. G. M. Gerritsen,
/// P. E. Martin (2003), "A model of human muscle energy expenditure", *Comput Methods Biomech
/// Biomed Engin* 6:99-111 — the alternative metabolic model of dynopt.
///
/// Rates per kg of muscle (W/kg), multiplied by the muscle mass m. With FT = 1 - r the
/// fast-twitch fraction, excitation u, activation a, normalised fibre length \f$\tilde l^M\f$,
/// fibre velocity in optimal lengths per second \f$\bar v = v^M / l^M_o\f$ (positive
/// lengthening), \f$F_{iso} = f_L(\tilde l^M)\f$ and the scaling S = 1.5 (primarily aerobic
/// activity; 1.0 for anaerobic):
///  - effective activation \f$A = u\f$ if \f$u > a\f$, else \f$(u + a)/2\f$;
///  - activation + maintenance: \f$\dot h_{AM} = (128\,FT + 25)\,A^{0.6}\, S\f$ for
///    \f$\tilde l^M \le 1\f$, and \f$(0.4 + 0.6 F_{iso})(128\,FT + 25)\, A^{0.6} S\f$ beyond;
///  - shortening (\f$\bar v \le 0\f$):
///    \f$\dot h_{SL} = -[\alpha_{S,ST}\,\bar v\, r + \alpha_{S,FT}\,\bar v\, FT]\, A^2 S\f$;
///    lengthening: \f$\dot h_{SL} = \alpha_L \bar v\, A\, S\f$; both times \f$F_{iso}\f$ when
///    \f$\tilde l^M > 1\f$; \f$\alpha_{S,FT} = 153/\bar v_{max,FT}\f$,
///    \f$\alpha_{S,ST} = 100/\bar v_{max,ST}\f$, \f$\alpha_L = 4\alpha_{S,ST}\f$ (W/kg per
///    \f$l^M_o\f$/s), \f$\bar v_{max,FT}\f$ = the muscle's \f$v_{max}\f$ (Umberger used 12),
///    \f$\bar v_{max,ST} = \bar v_{max,FT}/2.5\f$;
///  - heat rate \f$\dot h_{AM} + \dot h_{SL}\f$ not below 1 W/kg (Umberger 2003 p. 104);
///  - mechanical work rate \f$\dot w = -F_{CE} v^M / m\f$ (negative work included).
/// The structure follows the smooth implementation by Falisse et al. (2019, *J R Soc
/// Interface* 16:20190402, `getMetabolicEnergySmooth2003all`), written here from the equations.
///
/// **Smoothing**: the u > a switch uses \f$H(u - a)\f$ of width `excitation_smoothing` (0.01);
/// the shortening / lengthening switch \f$H(\bar v)\f$ of width `velocity_smoothing`
/// (0.01 \f$l^M_o\f$/s); the \f$\tilde l^M > 1\f$ switch \f$H(\tilde l^M - 1)\f$ of width
/// `length_smoothing` (0.005); \f$A^{0.6}\f$ is evaluated as \f$(A^2 + \epsilon^2)^{0.3}\f$ with
/// \f$\epsilon\f$ = `activation_floor` (1e-4) so that its derivative is finite at A = 0; the
/// 1 W/kg floor uses a softplus of width `power_smoothing` (0.01 W/kg).
#include "bodies/metabolics/muscle_metabolics.hpp"
#include "engine/core/scalar.hpp"

namespace dynopt::bodies {

/// Model constants and options.
struct Umberger2003Parameters {
  double scaling = 1.5;                    ///< S (1.5 aerobic, 1.0 anaerobic)
  bool enforce_minimum_heat_rate = true;   ///< heat >= 1 W/kg
  bool include_negative_work = true;       ///< keep \f$\dot w < 0\f$ when lengthening
  double excitation_smoothing = 0.01;      ///< width of the u > a switch (dimensionless)
  double velocity_smoothing = 0.01;        ///< width of the v switch (\f$l^M_o\f$/s)
  double length_smoothing = 0.005;         ///< width of the l > l_opt switch (normalised)
  double activation_floor = 1e-4;          ///< \f$\epsilon\f$ in \f$(A^2+\epsilon^2)^{0.3}\f$
  double power_smoothing = 0.01;           ///< width of the 1 W/kg floor (W/kg)

  /// Throws InputError on non-positive widths or scaling.
  void validate() const;
};

/// Smooth Umberger et al. (2003) model (see file comment). Stateless, const, thread-safe.
class Umberger2003Metabolics {
 public:
  explicit Umberger2003Metabolics(const Umberger2003Parameters& parameters = {});
  const Umberger2003Parameters& parameters() const { return parameters_; }

  /// Rates (W) of one muscle. `activation_heat` holds the combined activation + maintenance
  /// heat \f$m\dot h_{AM}\f$, `maintenance_heat` is 0.
  template <class T>
  MetabolicRates<T> calcRates(const MetabolicMuscleParameters& muscle,
                              const MetabolicInputs<T>& in) const;

 private:
  Umberger2003Parameters parameters_;
};

#define DYNOPT_UMBERGER_EXTERN(T)                                          \
  extern template MetabolicRates<T> Umberger2003Metabolics::calcRates<T>( \
      const MetabolicMuscleParameters&, const MetabolicInputs<T>&) const;
DYNOPT_UMBERGER_EXTERN(double)
DYNOPT_UMBERGER_EXTERN(Dual)
DYNOPT_UMBERGER_EXTERN(Dual2)
#undef DYNOPT_UMBERGER_EXTERN

}  // namespace dynopt::bodies
