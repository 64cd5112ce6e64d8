/* The interface between the shared FMI 2.0 layer (fmu.c) and one test model (<Model>.c).
 *
 * fmu.c implements every fmi2 function, the Model Exchange state machine and the value
 * access; a model declares its variables by value reference and supplies its equations.
 * Value references: Reals 0..MAX_REALS-1 (stored in r[]), Integers 100.. (stored in i[]).
 * The modelDescription.xml next to each model (<Model>.xml) lists the same references.
 */
#ifndef ME_TEST_MODEL_H
#define ME_TEST_MODEL_H

#include "fmi2Functions.h"

#define MAX_REALS 16
#define MAX_INTEGERS 8
#define INTEGER_VR0 100

typedef struct {
    fmi2CallbackFunctions cb;
    char name[128];
    fmi2Type type;
    int mode;                 /* enum Mode in fmu.c */
    double time;
    double r[MAX_REALS];      /* Real variables by value reference */
    int i[MAX_INTEGERS];      /* Integer variables by value reference - INTEGER_VR0 */
    int flag;                 /* a discrete state of the model's own (e.g. the ball at rest) */
    int next_event_defined;   /* the time event the model asks for */
    double next_event;
    double n_derivatives;     /* calls of fmi2GetDerivatives */
    double n_steps;           /* calls of fmi2CompletedIntegratorStep */
    double n_directional;     /* calls of fmi2GetDirectionalDerivative */
} Model;

/* supplied by each model */
extern const char *const MODEL_GUID;
extern const int NX, NZ;              /* continuous states, event indicators */
extern const fmi2ValueReference STATE_VR[], DERIVATIVE_VR[];
void model_start(Model *m);           /* start values (fmi2Instantiate, fmi2Reset) */
void model_initialize(Model *m);      /* fmi2ExitInitializationMode: from the parameters */
void model_calculate(Model *m);       /* derivatives and outputs from time, states, inputs */
void model_event_indicators(Model *m, double z[]);
/* one round of the event iteration; info arrives with newDiscreteStatesNeeded, terminate
 * and valuesOfContinuousStatesChanged false and the current time event */
void model_event(Model *m, fmi2EventInfo *info);

/* optional (weak: a model without them does not provide the capability) */
fmi2Status model_directional_derivative(Model *m, const fmi2ValueReference unknown[], size_t n_unknown,
                                        const fmi2ValueReference known[], size_t n_known,
                                        const fmi2Real dv_known[], fmi2Real dv_unknown[]) __attribute__((weak));
/* Co-Simulation: advance time, states and outputs from m->time by h with inputs held */
fmi2Status model_do_step(Model *m, double h) __attribute__((weak));

#endif
