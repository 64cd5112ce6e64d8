<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Derivative"
  guid="{0b7f9973-ea95-d9d1-4713-d27942783c2a}"
  description="Approximate derivative as Modelica.Blocks.Continuous.Derivative: y = k s/(T s + 1) u, integrated exactly for an input held over each step"
  version="0.1.0"
  generationTool="vdcosim fmi2-export 0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <ModelExchange
    modelIdentifier="Derivative"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <CoSimulation
    modelIdentifier="Derivative"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Init" description="Type of initialization (Modelica.Blocks.Types.Init)">
      <Enumeration>
        <Item name="NoInit" value="1" description="No initial equation: x starts at x_start"/>
        <Item name="SteadyState" value="2" description="Steady state: der(x) = 0, i.e. x = u and y = 0 at the start"/>
        <Item name="InitialState" value="3" description="Initial state: x = x_start"/>
        <Item name="InitialOutput" value="4" description="Initial output: y = y_start, i.e. x = u - y_start T / k"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Debug: initialization, termination, solver statistics"/>
    <Category name="logCalls" description="Debug: every FMI function call with its arguments"/>
    <Category name="logStatusWarning" description="Warnings (always logged)"/>
    <Category name="logStatusError" description="Errors: the reason of every fmi2Error (always logged)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="k" valueReference="1" description="Gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="T" valueReference="2" description="Time constant (&gt; 0; T -&gt; 0 is the ideal derivative)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.01"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="initType" valueReference="3" description="Type of initialization (default SteadyState: y = 0 at the start, unlike Modelica&apos;s NoInit)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Init" start="2"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="x_start" valueReference="4" description="Initial value of the state x (initType NoInit or InitialState)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="y_start" valueReference="5" description="Initial value of the output y (initType InitialOutput)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="u" valueReference="6" description="Input signal (held over each communication step)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="y" valueReference="7" description="Approximate derivative k/T (u - x) of u (direct feedthrough from u)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="x" valueReference="8" description="State of the block: der(x) = (u - x)/T" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="der(x)" valueReference="9" description="Time derivative of the state, (u - x)/T (for Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real derivative="8"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="7" dependencies="6 8"/>
    </Outputs>
    <Derivatives>
      <Unknown index="9"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
