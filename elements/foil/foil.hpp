#pragma once
// The foil node (elements/foil/README.md): a point body (elements/point_body) with its lift as a
// component, which also reports the angle of attack and the lift in its output columns.
#include <string>
#include <vector>

#include "elements/foil/foil_lift.hpp"
#include "elements/point_body/point_body.hpp"

namespace cablenet {

class Foil final : public PointBody {
 public:
  /// A body of 1 or 2 cable ends (a paravane or a depressor; a bird in-line) with `lift` added.
  Foil(std::string id, std::string where, const PointBodyParams& params, const FoilLift& lift);
  const FoilLift& lift() const { return lift_; }

  /// `angle_of_attack [deg]`, `lift [N]` (|L|, model.md M40).
  std::vector<std::string> extra_columns() const override { return {"angle_of_attack [deg]", "lift [N]"}; }
  /// At the state's velocity and the placed depth (the converged step's: what the law read).
  void extra_values(const StateView& state, std::vector<double>& out) const override;

 private:
  FoilLift lift_;
};

}  // namespace cablenet
