#include "uplink.h"

int uplink_byte(oc_link_parser *link, uint8_t byte, oc_flight_sensors *sensors, oc_fc_reference *ref)
{
    oc_link_message msg;
    const int result = oc_link_feed(link, byte, &msg);
    uint8_t k;
    switch (result) {
    case OC_LINK_ARM:
        sensors->arm_command = OC_ARM_REQUEST;
        break;
    case OC_LINK_DISARM:
        sensors->arm_command = OC_DISARM_REQUEST;
        break;
    case OC_LINK_POSITION:
        for (k = 0; k < 3; ++k) {
            sensors->p_N[k] = msg.p_N[k];
            sensors->v_N[k] = msg.v_N[k];
        }
        break;
    case OC_LINK_SETPOINT:
        for (k = 0; k < 3; ++k) ref->p_N[k] = msg.p_N[k];
        ref->yaw_rad = msg.yaw_rad;
        break;
    default:
        break;
    }
    return result;
}
