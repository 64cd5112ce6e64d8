"""Discrete-typed test FMU for mapped connections: Integer and Boolean outputs that change at
every step, and inputs echoed by outputs (read when asked, so a row shows the input as set).

Each fmi2DoStep:  steps += 1;  level = 1 + steps mod n;  odd = steps is odd.
code_out = code and on_out = on at any time (direct feedthrough).
The tests declare `level`, `code` and `code_out` Enumerations by rewriting the model
description (pythonfmu writes Integers); FMI 2.0 passes Enumerations as Integers.
"""

from pythonfmu import Boolean, Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer


class Selector(Fmi2Slave):
    description = "Cycling level, toggling flag, echoed inputs (third-party test FMU made with pythonfmu)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.n = 3
        self.steps = 0
        self.level = 1
        self.odd = False
        self.code = 0
        self.on = False
        P, I, O = Fmi2Causality.parameter, Fmi2Causality.input, Fmi2Causality.output
        FIX, DIS = Fmi2Variability.fixed, Fmi2Variability.discrete
        self.register_variable(Integer("n", causality=P, variability=FIX))
        self.register_variable(Integer("level", causality=O, variability=DIS))
        self.register_variable(Boolean("odd", causality=O, variability=DIS))
        self.register_variable(Integer("code", causality=I, variability=DIS))
        self.register_variable(Boolean("on", causality=I, variability=DIS))
        self.register_variable(Integer("code_out", causality=O, variability=DIS, getter=lambda: self.code))
        self.register_variable(Boolean("on_out", causality=O, variability=DIS, getter=lambda: self.on))

    def do_step(self, current_time, step_size):
        self.steps += 1
        self.level = 1 + self.steps % self.n
        self.odd = self.steps % 2 == 1
        return True
