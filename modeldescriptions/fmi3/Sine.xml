<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="Sine"
  instantiationToken="{582a2fee-96e8-3dda-5141-62e824ad9949}"
  description="Sine wave as Modelica.Blocks.Sources.Sine: offset + amplitude sin(2 pi f (time - startTime) + phase) from startTime, offset before"
  version="0.1.0"
  generationTool="vdcosim fmi2-export 0.1.0"
  variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="Sine"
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
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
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
    <Float64 name="amplitude" valueReference="1" description="Amplitude of the sine wave" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Float64 name="f" valueReference="2" description="Frequency of the sine wave" causality="parameter" variability="fixed" initial="exact" unit="Hz" start="1"/>
    <Float64 name="phase" valueReference="3" description="Phase of the sine wave at startTime" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0"/>
    <Float64 name="offset" valueReference="4" description="Offset of the output" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="startTime" valueReference="5" description="Output = offset for time &lt; startTime" causality="parameter" variability="fixed" initial="exact" unit="s" start="0"/>
    <Float64 name="y" valueReference="6" description="offset + amplitude sin(2 pi f (time - startTime) + phase) from startTime on" causality="output" variability="continuous" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="6" dependencies=""/>
    <InitialUnknown valueReference="6"/>
  </ModelStructure>
</fmiModelDescription>
