"""Python values as the YAML text formsim's loader reads: one spelling for `set=` overrides
and dict scenarios, so both get the checks and errors a file gets."""

import math
import numbers


def number_text(value):
    """A bool, integer or real as YAML text, or None for anything else. Floats are written in
    their shortest exact form (repr), so nothing is rounded; NaN and the infinities as YAML
    spells them."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        x = float(value)
        if math.isnan(x):
            return ".nan"
        if math.isinf(x):
            return ".inf" if x > 0 else "-.inf"
        return repr(x)
    return None
