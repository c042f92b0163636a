#include <mbshell/core/parameters.h>

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace mbshell
{
  using namespace dealii;

  namespace
  {
    std::string
    with_precision(const double x, const int digits)
    {
      std::ostringstream s;
      s.precision(digits);
      s << x;
      return s.str();
    }

  } // namespace

  std::string
  exact_text(const double x)
  {
    if (!std::isfinite(x))
      return with_precision(x, 6);
    for (int digits = 6; digits < 17; ++digits)
      if (std::strtod(with_precision(x, digits).c_str(), nullptr) == x)
        return with_precision(x, digits);
    return with_precision(x, 17);
  }

  ExactDouble::ExactDouble(const double lower_bound, const double upper_bound)
    : Patterns::Double(lower_bound, upper_bound)
    , lower(lower_bound)
    , upper(upper_bound)
  {
  }

  std::string
  ExactDouble::description(const OutputStyle style) const
  {
    // deal.II's text with each bound's 6-digit rendering replaced.
    std::string text = Patterns::Double::description(style);
    for (const double bound : {lower, upper})
      {
        const std::string rounded = with_precision(bound, 6),
                          exact   = exact_text(bound);
        if (rounded == exact)
          continue;
        for (std::size_t at = text.find(rounded); at != std::string::npos;
             at             = text.find(rounded, at + exact.size()))
          text.replace(at, rounded.size(), exact);
      }
    return text;
  }

  std::unique_ptr<Patterns::PatternBase>
  ExactDouble::clone() const
  {
    return std::make_unique<ExactDouble>(lower, upper);
  }
} // namespace mbshell
