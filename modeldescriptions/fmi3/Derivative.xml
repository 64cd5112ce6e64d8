<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="Derivative"
  instantiationToken="{726ab6cf-624a-60de-b741-456b40165ea5}"
  description="Approximate derivative as Modelica.Blocks.Continuous.Derivative: y = k s/(T s + 1) u, integrated exactly for an input held over each step"
  version="0.1.0"
  generationTool="vdcosim fmi2-export 0.1.0"
  variableNamingConvention="structured">
  <ModelExchange
    modelIdentifier="Derivative"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="false"
    providesAdjointDerivatives="false"
    providesPerElementDependencies="false"
    needsCompletedIntegratorStep="false"
    providesEvaluateDiscreteStates="false"/>
  <CoSimulation
    modelIdentifier="Derivative"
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
  <TypeDefinitions>
    <EnumerationType name="Init" description="Type of initialization (Modelica.Blocks.Types.Init)">
      <Item name="NoInit" value="1" description="No initial equation: x starts at x_start"/>
      <Item name="SteadyState" value="2" description="Steady state: der(x) = 0, i.e. x = u and y = 0 at the start"/>
      <Item name="InitialState" value="3" description="Initial state: x = x_start"/>
      <Item name="InitialOutput" value="4" description="Initial output: y = y_start, i.e. x = u - y_start T / k"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Debug: initialization, termination, solver statistics"/>
    <Category name="logCalls" description="Debug: every FMI function call with its arguments"/>
    <Category name="logStatusWarning" description="Warnings (always logged)"/>
    <Category name="logStatusError" description="Errors: the reason of every fmi3Error (always logged)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="k" valueReference="1" description="Gain" causality="parameter" variability="fixed" initial="exact" unit="1" start="1"/>
    <Float64 name="T" valueReference="2" description="Time constant (&gt; 0; T -&gt; 0 is the ideal derivative)" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.01"/>
    <Enumeration name="initType" valueReference="3" description="Type of initialization (default SteadyState: y = 0 at the start, unlike Modelica&apos;s NoInit)" causality="parameter" variability="fixed" initial="exact" declaredType="Init" start="2"/>
    <Float64 name="x_start" valueReference="4" description="Initial value of the state x (initType NoInit or InitialState)" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="y_start" valueReference="5" description="Initial value of the output y (initType InitialOutput)" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="u" valueReference="6" description="Input signal (held over each communication step)" causality="input" variability="continuous" start="0"/>
    <Float64 name="y" valueReference="7" description="Approximate derivative k/T (u - x) of u (direct feedthrough from u)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="x" valueReference="8" description="State of the block: der(x) = (u - x)/T" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="der(x)" valueReference="9" description="Time derivative of the state, (u - x)/T (for Model Exchange)" causality="local" variability="continuous" initial="calculated" derivative="8"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="7" dependencies="6 8"/>
    <ContinuousStateDerivative valueReference="9"/>
    <InitialUnknown valueReference="7"/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="9"/>
  </ModelStructure>
</fmiModelDescription>
