<?xml version="1.0" encoding="utf-8" ?>
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <EndTime>1.5</EndTime>
  <BaseStepSize>1e-3</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>
    <Simulator name="m1" source="fmus/MassSpringDamper.fmu"/>
    <Simulator name="m2" source="fmus/MassSpringDamper.fmu"/>
  </Simulators>
  <Functions>
    <Sum name="s" inputCount="2"/>
  </Functions>
  <Connections>
    <VariableGroupConnection>
      <VariableGroup simulator="m1" name="mass"/>
      <VariableGroup simulator="m2" name="base"/>
    </VariableGroupConnection>    <VariableConnection>
      <Variable simulator="m1" name="x"/>
      <Variable simulator="m2" name="x_base"/>
    </VariableConnection>
  </Connections>
</OspSystemStructure>
