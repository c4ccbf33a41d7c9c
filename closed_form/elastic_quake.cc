#include "closed_form/elastic_quake.h"

#include "base/parameter_range_check.h"
#include "closed_form/numerics/bracketed_root.h"

#include <cmath>

namespace penetrator::closed_form
{
  double flat_punch_compliance(const double youngs_modulus, const double poissons_ratio, const double radius)
  {
    base::check_parameter_range("Soil/Young's modulus", youngs_modulus, "Pa", base::positive());
    base::check_parameter_range("Soil/Poisson's ratio", poissons_ratio, "", {-1.0, false, 0.5, false});
    base::check_parameter_range("Penetrator/Shell radius", radius, "m", base::positive());
    return (1.0 - poissons_ratio * poissons_ratio) / (2.0 * youngs_modulus * radius);
  }

  std::vector<ImpactRecord> quake_corrected_impact_sequence(const ClosedFormPenetrationModel &model,
                                                            const double initial_depth, const double impact_energy,
                                                            const unsigned int number_of_impacts,
                                                            const double compliance)
  {
    base::check_parameter_range("Impacts/Impact energy", impact_energy, "J", base::positive());
    base::check_parameter_range("the elastic quake's compliance", compliance, "m/N", base::non_negative());
    const auto elastic_energy = [&](const double depth) {
      const double force = model.resistance(depth);
      return 0.5 * compliance * force * force;
    };
    std::vector<ImpactRecord> sequence{{0, initial_depth, 0.0, model.stage(initial_depth)}};
    sequence.reserve(number_of_impacts + 1);
    double depth = initial_depth;
    for (unsigned int blow = 1; blow <= number_of_impacts; ++blow)
      {
        const double available = model.energy_function(depth) + impact_energy;
        // The energy left for plastic work at depth x; it falls as x grows
        // (G and F both grow past the static sinkage), so the rigid-plastic
        // depth, where the elastic share is still to be paid, bounds the root.
        const auto surplus = [&](const double x) {
          return available - model.energy_function(x) - elastic_energy(x);
        };
        double next = depth;
        if (surplus(depth) > 0.0)
          {
            const double rigid_plastic = model.depth_at_energy(available);
            // An elastic share below the round-off of G leaves the rigid-plastic depth.
            next = surplus(rigid_plastic) >= 0.0 ? rigid_plastic
                                                 : find_bracketed_root(surplus, depth, rigid_plastic, 1e-12);
          }
        sequence.push_back({blow, next, next - depth, model.stage(next)});
        depth = next;
      }
    return sequence;
  }
} // namespace penetrator::closed_form
