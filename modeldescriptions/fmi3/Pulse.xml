<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="Pulse"
  instantiationToken="{0be5ea4b-4904-717b-226a-60b3f0083f71}"
  description="Pulse train as Modelica.Blocks.Sources.Pulse: offset + amplitude during width % of each period from startTime, nperiod times"
  version="0.1.0"
  generationTool="vdcosim fmi2-export 0.1.0"
  variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="Pulse"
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
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="amplitude" valueReference="1" description="Height of the pulse" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Float64 name="width" valueReference="2" description="Width of the pulse in percent of the period, in (0, 100]" causality="parameter" variability="fixed" initial="exact" unit="1" start="50"/>
    <Float64 name="period" valueReference="3" description="Time of one period" causality="parameter" variability="fixed" initial="exact" unit="s" start="1"/>
    <Int32 name="nperiod" valueReference="4" description="Number of periods (&lt; 0 means infinite)" causality="parameter" variability="fixed" initial="exact" start="-1"/>
    <Float64 name="offset" valueReference="5" description="Offset of the output" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="startTime" valueReference="6" description="Output = offset for time &lt; startTime" causality="parameter" variability="fixed" initial="exact" unit="s" start="0"/>
    <Float64 name="y" valueReference="7" description="The pulse" causality="output" variability="continuous" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="7" dependencies=""/>
    <InitialUnknown valueReference="7"/>
  </ModelStructure>
</fmiModelDescription>
