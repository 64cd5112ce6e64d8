<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="MassSpringDamper"
  instantiationToken="{93702722-80ee-d455-a8ca-211fdf1fb624}"
  description="Single-DOF mass-spring-damper on a moving base (lab experiment 2): m x&apos;&apos; = -k (x - x_base) - c (v - v_base)"
  version="0.1.0"
  generationTool="vdcosim fmi2-export 0.1.0"
  variableNamingConvention="structured">
  <ModelExchange
    modelIdentifier="MassSpringDamper"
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
    modelIdentifier="MassSpringDamper"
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
    <Category name="logStatusError" description="Errors: the reason of every fmi3Error (always logged)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="5" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="m" valueReference="1" description="Mass (must be &gt; 0)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="450"/>
    <Float64 name="k" valueReference="2" description="Spring stiffness (must be &gt; 0)" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="26519"/>
    <Float64 name="c" valueReference="3" description="Damping coefficient (&gt;= 0); c &lt; c_critical under-damped, = critically damped, &gt; over-damped" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="1000"/>
    <Float64 name="x0" valueReference="4" description="Initial displacement of the mass from static equilibrium" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="v0" valueReference="5" description="Initial velocity of the mass" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="0"/>
    <Float64 name="x_base" valueReference="6" description="Base displacement (held over each communication step)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="v_base" valueReference="7" description="Base velocity seen by the damper (leave 0 for a spring-only base drive)" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="x" valueReference="8" description="Displacement of the mass from static equilibrium" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="v" valueReference="9" description="Velocity of the mass" causality="output" variability="continuous" initial="calculated" unit="m/s" derivative="8"/>
    <Float64 name="a" valueReference="10" description="Acceleration of the mass" causality="output" variability="continuous" initial="calculated" unit="m/s2" derivative="9"/>
    <Float64 name="c_critical" valueReference="11" description="Critical damping 2 sqrt(k m)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N.s/m"/>
    <Float64 name="zeta" valueReference="12" description="Damping ratio c / c_critical" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="8" dependencies="8"/>
    <Output valueReference="9" dependencies="9"/>
    <Output valueReference="10" dependencies="6 7 8 9"/>
    <ContinuousStateDerivative valueReference="9"/>
    <ContinuousStateDerivative valueReference="10"/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="10"/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="12"/>
  </ModelStructure>
</fmiModelDescription>
