#include <mbshell/core/exceptions.h>
#include <mbshell/shell/self_contact.h>

#include <algorithm>
#include <vector>

namespace mbshell
{
  namespace shell
  {
    namespace
    {
      struct XZ
      {
        double x, z;
      };

      /// The sign of the turn a -> b -> c.
      double
      orientation(const XZ &a, const XZ &b, const XZ &c)
      {
        return (b.x - a.x) * (c.z - a.z) - (b.z - a.z) * (c.x - a.x);
      }

      /// Whether the chords ab and cd cross at interior points.
      bool
      cross(const XZ &a, const XZ &b, const XZ &c, const XZ &d)
      {
        return orientation(a, b, c) * orientation(a, b, d) < 0. &&
               orientation(c, d, a) * orientation(c, d, b) < 0.;
      }
    } // namespace

    std::string
    self_contact(const BSplineCurve &curve, const dealii::Vector<double> &q)
    {
      // Four chords per element: two pieces of a smooth curve that cross
      // have crossing chords (a grazing touch aside), at a cost that stays
      // small beside a continuation step.
      const unsigned int n = 4 * curve.n_elements();
      std::vector<XZ>    p(n + 1);
      for (unsigned int i = 0; i <= n; ++i)
        {
          const auto c = curve.evaluate(q, double(i) / n);
          p[i]         = {c.x, c.z};
        }
      if (p[0].z <= p[n].z)
        return "the poles have crossed (z_north = " + format(p[0].z) +
               " <= z_south = " + format(p[n].z) + ")";
      for (unsigned int i = 1; i < n; ++i)
        if (p[i].x < 0.)
          return "the meridian crosses the axis at xi = " +
                 format(double(i) / n);
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int j = i + 2; j < n; ++j)
          if (std::max(p[j].z, p[j + 1].z) >= std::min(p[i].z, p[i + 1].z) &&
              std::min(p[j].z, p[j + 1].z) <= std::max(p[i].z, p[i + 1].z) &&
              cross(p[i], p[i + 1], p[j], p[j + 1]))
            return "the meridian crosses itself between xi = " +
                   format(double(i) / n) + " and xi = " + format(double(j) / n);
      return "";
    }
  } // namespace shell
} // namespace mbshell
