/* The parameter block: generated from the Python design (omnicopter export-gains), in one place. */
#include "params.h"
#include "oc_params_generated.h"

const oc_flight_params *board_flight_params(void)
{
    return &OC_FLIGHT_PARAMS;
}
