<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="Ramp"
  instantiationToken="{ad1625a3-ceff-f801-a7f7-7b1be5959194}"
  description="Ramp as Modelica.Blocks.Sources.Ramp: offset, rising by height over duration from startTime (duration = 0: a step)"
  version="0.1.0"
  generationTool="vdcosim fmi2-export 0.1.0"
  variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="Ramp"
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
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Debug: initialization, termination, solver statistics"/>
    <Category name="logCalls" description="Debug: every FMI function call with its arguments"/>
    <Category name="logStatusWarning" description="Warnings (always logged)"/>
    <Category name="logStatusError" description="Errors: the reason of every fmi3Error (always logged)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="3" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="height" valueReference="1" description="Height of the ramp" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Float64 name="duration" valueReference="2" description="Duration of the ramp (&gt;= 0; 0 gives a step of height at startTime)" causality="parameter" variability="fixed" initial="exact" unit="s" start="2"/>
    <Float64 name="offset" valueReference="3" description="Offset of the output" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="startTime" valueReference="4" description="Output = offset for time &lt; startTime" causality="parameter" variability="fixed" initial="exact" unit="s" start="0"/>
    <Float64 name="y" valueReference="5" description="The ramp" causality="output" variability="continuous" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="5" dependencies=""/>
    <InitialUnknown valueReference="5"/>
  </ModelStructure>
</fmiModelDescription>
