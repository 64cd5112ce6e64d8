<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="Add"
  instantiationToken="{29f3f5dd-5fc7-75f7-569a-f848c7405a71}"
  description="Sum as Modelica.Blocks.Math.Add: y = k1 u1 + k2 u2"
  version="0.1.0"
  generationTool="vdcosim fmi2-export 0.1.0"
  variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="Add"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="false"
    providesAdjointDerivatives="false"
    providesPerElementDependencies="false"
    canHandleVariableCommunicationStepSize="true"
    maxOutputDerivativeOrder="0"
    providesIntermediateUpdate="false"
    mightReturnEarlyFromDoStep="false"
    canReturnEarlyAfterIntermediateUpdate="false"
    hasEventMode="false"
    providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Debug: initialization, termination, solver statistics"/>
    <Category name="logCalls" description="Debug: every FMI function call with its arguments"/>
    <Category name="logStatusWarning" description="Warnings (always logged)"/>
    <Category name="logStatusError" description="Errors: the reason of every fmi3Error (always logged)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="k1" valueReference="1" description="Gain of input u1 (dimensionless, tunable)" causality="parameter" variability="tunable" initial="exact" unit="1" start="1"/>
    <Float64 name="k2" valueReference="2" description="Gain of input u2 (dimensionless, tunable)" causality="parameter" variability="tunable" initial="exact" unit="1" start="1"/>
    <Float64 name="u1" valueReference="3" description="First input" causality="input" variability="continuous" start="0"/>
    <Float64 name="u2" valueReference="4" description="Second input" causality="input" variability="continuous" start="0"/>
    <Float64 name="y" valueReference="5" description="y = k1 u1 + k2 u2 (direct feedthrough from u1 and u2)" causality="output" variability="continuous" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="5" dependencies="3 4"/>
    <InitialUnknown valueReference="5"/>
  </ModelStructure>
</fmiModelDescription>
