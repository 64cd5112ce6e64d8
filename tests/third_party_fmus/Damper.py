"""A linear damper: F = -c v, evaluated on every get (a true direct feedthrough), declaring
no `dependencies` (third-party test FMU made with pythonfmu)."""

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


class Damper(Fmi2Slave):
    description = "Damper F = -c v (direct feedthrough; no declared dependencies)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.c = 3.0
        self.v = 0.0
        self.register_variable(Real("c", causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed))
        self.register_variable(Real("v", causality=Fmi2Causality.input, variability=Fmi2Variability.continuous))
        self.register_variable(
            Real("F", causality=Fmi2Causality.output, variability=Fmi2Variability.continuous,
                 getter=lambda: -self.c * self.v))

    def do_step(self, current_time, step_size):
        return True
