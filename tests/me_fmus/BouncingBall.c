/* A bouncing ball, as the Modelica Reference FMUs' BouncingBall: h' = v, v' = -g; the event
 * indicator is h; at an impact (h <= 0 with v < 0) the ball leaves with v = -e v, and when that
 * speed is below v_min it stays at rest (h = 0, v = 0, the indicator a constant 1). */
#include <float.h>

#include "model.h"

enum { H, DER_H, V, DER_V, G, E, V_MIN };
enum { BOUNCES = INTEGER_VR0 };

const char *const MODEL_GUID = "{me-test-bouncingball}";
const int NX = 2, NZ = 1;
const fmi2ValueReference STATE_VR[] = {H, V}, DERIVATIVE_VR[] = {DER_H, DER_V};

void model_start(Model *m) {
    m->r[H] = 1;
    m->r[V] = 0;
    m->r[G] = 9.81;
    m->r[E] = 0.7;
    m->r[V_MIN] = 0.1;
}

void model_initialize(Model *m) { m->flag = 0; m->i[BOUNCES - INTEGER_VR0] = 0; }

void model_calculate(Model *m) {
    int at_rest = m->flag;
    m->r[DER_H] = at_rest ? 0 : m->r[V];
    m->r[DER_V] = at_rest ? 0 : -m->r[G];
}

void model_event_indicators(Model *m, double z[]) { z[0] = m->flag ? 1 : m->r[H]; }

void model_event(Model *m, fmi2EventInfo *info) {
    if (!m->flag && m->r[H] <= 0 && m->r[V] < 0) {
        m->r[H] = DBL_MIN; /* just above the floor: the indicator does not sit on zero */
        m->r[V] = -m->r[E] * m->r[V];
        m->i[BOUNCES - INTEGER_VR0] += 1;
        if (m->r[V] < m->r[V_MIN]) {
            m->r[V] = 0;
            m->flag = 1;
        }
        info->valuesOfContinuousStatesChanged = fmi2True;
    }
}
