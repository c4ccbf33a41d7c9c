#pragma once

// The tests' own quadrature, independent of the adaptive rule the model uses:
// composite 20-point Gauss-Legendre on equal panels. The integrands of the
// closed-form model are analytic on intervals of order one: 4 panels of 20
// points integrate them to round-off.

#include <deal.II/base/quadrature_lib.h>

namespace penetrator::test
{
  template <typename Function>
  double composite_gauss(const Function &f, const double a, const double b, const unsigned int panels = 4)
  {
    static const dealii::QGauss<1> rule(20);
    const double width = (b - a) / panels;
    double sum = 0.0;
    for (unsigned int panel = 0; panel < panels; ++panel)
      for (unsigned int q = 0; q < rule.size(); ++q)
        sum += rule.weight(q) * f(a + width * (panel + rule.point(q)[0]));
    return sum * width;
  }
} // namespace penetrator::test
