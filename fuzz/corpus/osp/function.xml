<?xml version="1.0" encoding="utf-8" ?>
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <EndTime>1.5</EndTime>
  <BaseStepSize>1e-3</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>
    <Simulator name="m2" source="fmus/MassSpringDamper.fmu"/>
    <Simulator name="m1" source="fmus/MassSpringDamper.fmu" stepSize="1e-3">
      <InitialValues>
        <InitialValue variable="x0"><Real value="0.01"/></InitialValue>
      </InitialValues>
    </Simulator>
    <Simulator name="pulse" source="fmus/Pulse.fmu">
      <InitialValues>
        <InitialValue variable="amplitude"><Real value="0.05"/></InitialValue>
        <InitialValue variable="period"><Real value="10.0"/></InitialValue>
        <InitialValue variable="startTime"><Real value="0.2"/></InitialValue>
      </InitialValues>
    </Simulator>
  </Simulators>
  <Functions>
    <LinearTransformation name="scale" factor="2.0" offset="0.01"/>
  </Functions>
  <Connections>
    <SignalConnection>
      <Variable simulator="pulse" name="y"/>
      <Signal function="scale" name="in"/>
    </SignalConnection>
    <SignalConnection>
      <Signal function="scale" name="out"/>
      <Variable simulator="m1" name="x_base"/>
    </SignalConnection>
    <VariableGroupConnection>
      <VariableGroup simulator="m2" name="base"/>
      <VariableGroup simulator="m1" name="mass"/>
    </VariableGroupConnection>
  </Connections>
</OspSystemStructure>
