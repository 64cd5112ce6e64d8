<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="MassSpringDamper"
  guid="{6952f652-a5d0-f3fe-ff7e-0b710e140258}"
  description="Single-DOF mass-spring-damper on a moving base (lab experiment 2): m x&apos;&apos; = -k (x - x_base) - c (v - v_base)"
  version="0.1.0"
  generationTool="vdcosim fmi2-export 0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <ModelExchange
    modelIdentifier="MassSpringDamper"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <CoSimulation
    modelIdentifier="MassSpringDamper"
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
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Debug: initialization, termination, solver statistics"/>
    <Category name="logCalls" description="Debug: every FMI function call with its arguments"/>
    <Category name="logStatusWarning" description="Warnings (always logged)"/>
    <Category name="logStatusError" description="Errors: the reason of every fmi2Error (always logged)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="5" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="m" valueReference="1" description="Mass (must be &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="450"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="k" valueReference="2" description="Spring stiffness (must be &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="26519"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="c" valueReference="3" description="Damping coefficient (&gt;= 0); c &lt; c_critical under-damped, = critically damped, &gt; over-damped" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="1000"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="x0" valueReference="4" description="Initial displacement of the mass from static equilibrium" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="v0" valueReference="5" description="Initial velocity of the mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="x_base" valueReference="6" description="Base displacement (held over each communication step)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="v_base" valueReference="7" description="Base velocity seen by the damper (leave 0 for a spring-only base drive)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="x" valueReference="8" description="Displacement of the mass from static equilibrium" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="v" valueReference="9" description="Velocity of the mass" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="8"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="a" valueReference="10" description="Acceleration of the mass" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="9"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="c_critical" valueReference="11" description="Critical damping 2 sqrt(k m)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="zeta" valueReference="12" description="Damping ratio c / c_critical" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="8" dependencies="8"/>
      <Unknown index="9" dependencies="9"/>
      <Unknown index="10" dependencies="6 7 8 9"/>
    </Outputs>
    <Derivatives>
      <Unknown index="9"/>
      <Unknown index="10"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
