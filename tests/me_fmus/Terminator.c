/* x' = -a x, x(0) = 1, that asks the master to end the run at t_stop: a time event there,
 * whose fmi2NewDiscreteStates returns terminateSimulation = true. */
#include "model.h"

enum { X, DER_X, A, T_STOP };

const char *const MODEL_GUID = "{me-test-terminator}";
const int NX = 1, NZ = 0;
const fmi2ValueReference STATE_VR[] = {X}, DERIVATIVE_VR[] = {DER_X};

void model_start(Model *m) {
    m->r[X] = 1;
    m->r[A] = 1;
    m->r[T_STOP] = 1.55;
}

void model_initialize(Model *m) {
    m->next_event_defined = 1;
    m->next_event = m->r[T_STOP];
}

void model_calculate(Model *m) { m->r[DER_X] = -m->r[A] * m->r[X]; }
void model_event_indicators(Model *m, double z[]) { (void)m; (void)z; }

void model_event(Model *m, fmi2EventInfo *info) {
    if (m->time >= m->r[T_STOP] - 1e-12) info->terminateSimulation = fmi2True;
}
