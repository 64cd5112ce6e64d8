/* x' = -x whose event iteration at the time event t_event never settles:
 * fmi2NewDiscreteStates there always answers newDiscreteStatesNeeded = true (and counts the
 * rounds in `iterations`). A master must stop it after a stated bound, with an error. */
#include "model.h"

enum { X, DER_X, T_EVENT, ITERATIONS };

const char *const MODEL_GUID = "{me-test-neversettles}";
const int NX = 1, NZ = 0;
const fmi2ValueReference STATE_VR[] = {X}, DERIVATIVE_VR[] = {DER_X};

void model_start(Model *m) {
    m->r[X] = 1;
    m->r[T_EVENT] = 0.5;
}

void model_initialize(Model *m) {
    m->next_event_defined = 1;
    m->next_event = m->r[T_EVENT];
}

void model_calculate(Model *m) { m->r[DER_X] = -m->r[X]; }
void model_event_indicators(Model *m, double z[]) { (void)m; (void)z; }

void model_event(Model *m, fmi2EventInfo *info) {
    if (m->time >= m->r[T_EVENT] - 1e-12) {
        info->newDiscreteStatesNeeded = fmi2True;
        m->r[ITERATIONS] += 1;
    }
}
