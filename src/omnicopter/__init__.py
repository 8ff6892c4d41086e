"""omnicopter: model, control and simulation of the Omnicopter MAV.

Reproduces and extends Long, Lyttle and Cappelleri, "Linear control techniques applied to the Omnicopter
MAV in fixed vertical ducted fan angle configuration", ASME IDETC 2012, DETC2012-70486.
"""
from .errors import InputFileError, OmnicopterError, UnknownNameError
from .params import Vehicle, builtin_vehicles, load_vehicle

__version__ = "0.1.0"

__all__ = ["Vehicle", "load_vehicle", "builtin_vehicles", "InputFileError", "OmnicopterError",
           "UnknownNameError", "__version__"]
