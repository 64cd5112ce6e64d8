"""A point mass driven by a force: dv/dt = F/m, dx/dt = v (third-party test FMU made with
pythonfmu). Like the FMUs of libcosim's power-bond examples it declares no `dependencies`
in ModelStructure/Outputs, so by FMI 2.0 its outputs depend on every input, although v and
x are states: a master sees an algebraic loop wherever it is bonded by force and velocity."""

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


class Mass(Fmi2Slave):
    description = "Point mass m dv/dt = F (states v, x; no declared dependencies)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.m = 2.0
        self.F = 0.0
        self.v = 1.0
        self.x = 0.0
        self.register_variable(Real("m", causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed))
        self.register_variable(Real("F", causality=Fmi2Causality.input, variability=Fmi2Variability.continuous))
        self.register_variable(Real("v", causality=Fmi2Causality.output, variability=Fmi2Variability.continuous))
        self.register_variable(Real("x", causality=Fmi2Causality.output, variability=Fmi2Variability.continuous))

    def do_step(self, current_time, step_size):
        # exact for a force held over the step
        a = self.F / self.m
        self.x += self.v * step_size + 0.5 * a * step_size * step_size
        self.v += a * step_size
        return True
