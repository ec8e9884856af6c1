// Gauss-Legendre quadrature on one segment of the plane.
#pragma once

namespace planedem {

namespace detail {

  // Gauss-Legendre with 3 points: exact for integrands of degree <= 5. Every integrand of the
  // law is a product of two quadratics (or t times one), evaluated point-wise in the local
  // coordinate: no expanded products, no antiderivatives taken far from the region. The nodes
  // of a segment serve all the integrals taken over it.
  struct GaussNodes {
    double t[3], w[3];
  };

  inline GaussNodes gauss_nodes(double a, double b)
  {
    const double c = 0.5 * (a + b), h = 0.5 * (b - a), z = 0.7745966692414834 * h;
    return {{c - z, c, c + z}, {h * (5.0 / 9.0), h * (8.0 / 9.0), h * (5.0 / 9.0)}};
  }

  template <class Fn> inline double gauss3(double a, double b, Fn &&f)
  {
    const GaussNodes g = gauss_nodes(a, b);
    return g.w[0] * f(g.t[0]) + g.w[1] * f(g.t[1]) + g.w[2] * f(g.t[2]);
  }

}    // namespace detail

}    // namespace planedem
