"""omnicopter: model, control and simulation of the Omnicopter MAV.

Reproduces and extends Long, Lyttle and Cappelleri, "Linear control techniques applied to the Omnicopter
MAV in fixed vertical ducted fan angle configuration", ASME IDETC 2012, DETC2012-70486.
"""

__version__ = "0.1.0"

from .errors import InputFileError, OmnicopterError, UnknownNameError
from .params import Vehicle, builtin_vehicles, load_vehicle
from .results import SimResult
from .scenario import Scenario, builtin_scenarios, load_scenario
from .simulate import simulate  # the function; the module stays importable as omnicopter.simulate

__all__ = [
    "Vehicle",
    "load_vehicle",
    "builtin_vehicles",
    "Scenario",
    "load_scenario",
    "builtin_scenarios",
    "simulate",
    "SimResult",
    "InputFileError",
    "OmnicopterError",
    "UnknownNameError",
    "__version__",
]
