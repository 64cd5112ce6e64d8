/* A time-event staircase: `count` (Integer) and `y` (Real) step up by one at every multiple of
 * `period`, announced through nextEventTime; the state x integrates the staircase (x' = count),
 * so that a master that does not restart its solver at the steps shows it. */
#include <math.h>

#include "model.h"

enum { X, DER_X, Y, PERIOD };
enum { COUNT = INTEGER_VR0 };
#define COUNTER (m->i[COUNT - INTEGER_VR0])

const char *const MODEL_GUID = "{me-test-staircase}";
const int NX = 1, NZ = 0;
const fmi2ValueReference STATE_VR[] = {X}, DERIVATIVE_VR[] = {DER_X};

void model_start(Model *m) {
    m->r[X] = 0;
    m->r[PERIOD] = 1;
}

void model_initialize(Model *m) {
    COUNTER = (int)floor(m->time / m->r[PERIOD] + 1e-9);
    m->next_event_defined = 1;
    m->next_event = (COUNTER + 1) * m->r[PERIOD];
}

void model_calculate(Model *m) {
    m->r[DER_X] = COUNTER;
    m->r[Y] = COUNTER;
}

void model_event_indicators(Model *m, double z[]) { (void)m; (void)z; }

void model_event(Model *m, fmi2EventInfo *info) {
    (void)info;
    /* the master sets the time to nextEventTime; a rounding error's worth early still counts */
    if (m->time >= m->next_event - 1e-9 * m->r[PERIOD]) {
        COUNTER += 1;
        m->next_event = (COUNTER + 1) * m->r[PERIOD];
    }
}
