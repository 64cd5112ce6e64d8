/* A first-order lag y' = (u - y) / T offering both interfaces: as Model Exchange the master
 * integrates it; as Co-Simulation fmi2DoStep integrates it exactly for the input held over
 * the step, y(t + h) = u + (y(t) - u) exp(-h / T). The Integer output `interface` tells which
 * interface the master instantiated (fmi2Type: 0 Model Exchange, 1 Co-Simulation). */
#include <math.h>

#include "model.h"

enum { Y, DER_Y, U, T };
enum { INTERFACE = INTEGER_VR0 };

const char *const MODEL_GUID = "{me-test-lag}";
const int NX = 1, NZ = 0;
const fmi2ValueReference STATE_VR[] = {Y}, DERIVATIVE_VR[] = {DER_Y};

void model_start(Model *m) {
    m->r[Y] = 0;
    m->r[U] = 0;
    m->r[T] = 0.5;
}

void model_initialize(Model *m) { (void)m; }
void model_calculate(Model *m) {
    m->r[DER_Y] = (m->r[U] - m->r[Y]) / m->r[T];
    m->i[INTERFACE - INTEGER_VR0] = m->type;
}
void model_event_indicators(Model *m, double z[]) { (void)m; (void)z; }
void model_event(Model *m, fmi2EventInfo *info) { (void)m; (void)info; }

fmi2Status model_do_step(Model *m, double h) {
    double u = m->r[U];
    m->r[Y] = u + (m->r[Y] - u) * exp(-h / m->r[T]);
    m->time += h;
    return fmi2OK;
}
