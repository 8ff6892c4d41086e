#include "oc_link.h"

#include <string.h>

uint16_t oc_crc_x25(uint16_t crc, const uint8_t *b, int n)
{
    int i;
    for (i = 0; i < n; ++i) {
        uint8_t t = (uint8_t)(b[i] ^ (uint8_t)(crc & 0xFF));
        t = (uint8_t)(t ^ (uint8_t)(t << 4));
        crc = (uint16_t)((crc >> 8) ^ ((uint16_t)t << 8) ^ ((uint16_t)t << 3) ^ ((uint16_t)t >> 4));
    }
    return crc;
}

void oc_link_reset(oc_link_parser *p)
{
    memset(p, 0, sizeof *p);
}

/* A little-endian IEEE-754 single from the payload (both chips and the host are little-endian IEEE machines). */
static oc_real get_f32(const uint8_t *b)
{
    float f;
    memcpy(&f, b, 4);
    return (oc_real)f;
}

static int expected_len(uint8_t msg_id, uint8_t *extra)
{
    if (msg_id == OC_LINK_MSG_POSITION) {
        *extra = OC_LINK_POSITION_CRC_EXTRA;
        return OC_LINK_POSITION_PAYLOAD;
    }
    if (msg_id == OC_LINK_MSG_SETPOINT) {
        *extra = OC_LINK_SETPOINT_CRC_EXTRA;
        return OC_LINK_SETPOINT_PAYLOAD;
    }
    return -1;
}

static int finish(oc_link_parser *p, oc_link_message *m)
{
    uint8_t extra = 0;
    int k;
    p->state = 0;
    if (expected_len(p->msg_id, &extra) != p->len) {
        ++p->bad_frames;
        return OC_LINK_BAD_FRAME;
    }
    if (oc_crc_x25(p->crc, &extra, 1) != p->crc_received) {
        ++p->bad_frames;
        return OC_LINK_BAD_FRAME;
    }
    for (k = 0; k < 3; ++k) m->p_N[k] = get_f32(p->payload + 4 * k);
    if (p->msg_id == OC_LINK_MSG_POSITION) {
        for (k = 0; k < 3; ++k) m->v_N[k] = get_f32(p->payload + 12 + 4 * k);
        return OC_LINK_POSITION;
    }
    m->yaw_rad = get_f32(p->payload + 12);
    return OC_LINK_SETPOINT;
}

int oc_link_feed(oc_link_parser *p, uint8_t byte, oc_link_message *m)
{
    switch (p->state) {
    case 0:
        if (byte == 0xFE) {
            p->state = 1;
            p->crc = 0xFFFF;
            return OC_LINK_NONE;
        }
        if (byte == 'A') return OC_LINK_ARM;
        if (byte == 'D') return OC_LINK_DISARM;
        return OC_LINK_NONE;
    case 1: /* payload length: longer than any message of ours is not a frame of ours */
        p->crc = oc_crc_x25(p->crc, &byte, 1);
        if (byte > OC_LINK_MAX_PAYLOAD) {
            p->state = 0;
            ++p->bad_frames;
            return OC_LINK_BAD_FRAME;
        }
        p->len = byte;
        p->state = 2;
        return OC_LINK_NONE;
    case 2: /* sequence, system id, component id */
    case 3:
    case 4:
        p->crc = oc_crc_x25(p->crc, &byte, 1);
        ++p->state;
        return OC_LINK_NONE;
    case 5:
        p->crc = oc_crc_x25(p->crc, &byte, 1);
        p->msg_id = byte;
        p->idx = 0;
        p->state = p->len ? 6 : 7;
        return OC_LINK_NONE;
    case 6:
        p->crc = oc_crc_x25(p->crc, &byte, 1);
        p->payload[p->idx++] = byte;
        if (p->idx == p->len) p->state = 7;
        return OC_LINK_NONE;
    case 7:
        p->crc_received = byte;
        p->state = 8;
        return OC_LINK_NONE;
    default:
        p->crc_received = (uint16_t)(p->crc_received | (uint16_t)byte << 8);
        return finish(p, m);
    }
}
