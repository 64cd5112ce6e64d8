/* x' = x^2, x(0) = 1: x = 1 / (1 - t) escapes to infinity at t = 1, where every solver must
 * fail (a master reports the time and the reason). */
#include "model.h"

enum { X, DER_X };

const char *const MODEL_GUID = "{me-test-blowup}";
const int NX = 1, NZ = 0;
const fmi2ValueReference STATE_VR[] = {X}, DERIVATIVE_VR[] = {DER_X};

void model_start(Model *m) { m->r[X] = 1; }
void model_initialize(Model *m) { (void)m; }
void model_calculate(Model *m) { m->r[DER_X] = m->r[X] * m->r[X]; }
void model_event_indicators(Model *m, double z[]) { (void)m; (void)z; }
void model_event(Model *m, fmi2EventInfo *info) { (void)m; (void)info; }
