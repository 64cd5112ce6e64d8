<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="Square"
  instantiationToken="{14d1bf11-f18b-fbee-4108-e66607b056a4}"
  description="Symmetric square wave (not a Modelica block; as the Xcos/Simulink square generators): offset before startTime, then offset + amplitude for the first half of each period and offset - amplitude for the second"
  version="0.1.0"
  generationTool="vdcosim fmi2-export 0.1.0"
  variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="Square"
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
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="amplitude" valueReference="1" description="Amplitude: the output is offset + amplitude, then offset - amplitude" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Float64 name="period" valueReference="2" description="Time of one period (&gt; 0): high for the first half, low for the second" causality="parameter" variability="fixed" initial="exact" unit="s" start="1"/>
    <Float64 name="offset" valueReference="3" description="Offset of the output (its mean value from startTime on)" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="startTime" valueReference="4" description="Output = offset for time &lt; startTime" causality="parameter" variability="fixed" initial="exact" unit="s" start="0"/>
    <Float64 name="y" valueReference="5" description="The square wave" causality="output" variability="continuous" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="5" dependencies=""/>
    <InitialUnknown valueReference="5"/>
  </ModelStructure>
</fmiModelDescription>
