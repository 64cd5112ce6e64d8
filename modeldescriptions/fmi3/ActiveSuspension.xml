<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="ActiveSuspension"
  instantiationToken="{dcaaacee-c38a-9732-da55-f7cdcc3e96fa}"
  description="Active suspension plant (lab experiment 10, Quanser ASE-like): sprung and unsprung mass, suspension and tyre spring-dampers, actuator force Fc between body and tyre; states x1..x4, A and B as calculated parameters"
  version="0.1.0"
  generationTool="vdcosim fmi2-export 0.1.0"
  variableNamingConvention="structured">
  <ModelExchange
    modelIdentifier="ActiveSuspension"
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
    modelIdentifier="ActiveSuspension"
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
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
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
    <Float64 name="Ms" valueReference="1" description="Sprung mass (vehicle body, top plate); default of the Quanser ASE&apos;s order (issue 6)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="2.45"/>
    <Float64 name="Mus" valueReference="2" description="Unsprung mass (tyre, middle plate)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="1"/>
    <Float64 name="Ks" valueReference="3" description="Suspension spring stiffness (between body and tyre)" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="900"/>
    <Float64 name="Kus" valueReference="4" description="Tyre spring stiffness (between tyre and road)" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="2500"/>
    <Float64 name="Bs" valueReference="5" description="Suspension damping (between body and tyre)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="7.5"/>
    <Float64 name="Bus" valueReference="6" description="Tyre damping (between tyre and road)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="5"/>
    <Float64 name="x1_0" valueReference="7" description="Initial suspension travel x1 = zs - zus (from static equilibrium)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="x2_0" valueReference="8" description="Initial body velocity x2" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="0"/>
    <Float64 name="x3_0" valueReference="9" description="Initial tyre deflection x3 = zus - zr (relative to the road height zr at the start time)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="x4_0" valueReference="10" description="Initial tyre (wheel) velocity x4" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="0"/>
    <Float64 name="zr" valueReference="11" description="Road height under the tyre (held over each communication step; may jump, e.g. a square road)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="zr_dot" valueReference="12" description="Road height rate, seen by the tyre damper Bus (0 for a piecewise-constant road)" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="Fc" valueReference="13" description="Actuator force between body and tyre, positive pushing them apart (body up, tyre down)" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="x1" valueReference="14" description="State x1 = zs - zus: suspension travel (positive: extension)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="x2" valueReference="15" description="State x2 = d zs/dt: body (sprung-mass) velocity" causality="output" variability="continuous" initial="calculated" unit="m/s" derivative="18"/>
    <Float64 name="x3" valueReference="16" description="State x3 = zus - zr: tyre deflection (negative: compression beyond static)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="x4" valueReference="17" description="State x4 = d zus/dt: tyre (unsprung-mass) velocity" causality="output" variability="continuous" initial="calculated" unit="m/s" derivative="19"/>
    <Float64 name="zs" valueReference="18" description="Body (sprung-mass, top plate) position from static equilibrium" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="zus" valueReference="19" description="Tyre (unsprung-mass, middle plate) position from static equilibrium" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="acc_s" valueReference="20" description="Body (sprung-mass) acceleration (-Ks x1 - Bs (x2 - x4) + Fc) / Ms" causality="output" variability="continuous" initial="calculated" unit="m/s2" derivative="15"/>
    <Float64 name="acc_us" valueReference="21" description="Tyre (unsprung-mass) acceleration (Ks x1 + Bs (x2 - x4) - Kus x3 - Bus (x4 - zr_dot) - Fc) / Mus: the derivative of x4 for Model Exchange" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="17"/>
    <Float64 name="A11" valueReference="22" description="State matrix entry A(row 1, column 1) = 0 (1/s): d x1/dt per unit of x1" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="A12" valueReference="23" description="State matrix entry A(row 1, column 2) = 1 (1): d x1/dt per unit of x2" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="A13" valueReference="24" description="State matrix entry A(row 1, column 3) = 0 (1/s): d x1/dt per unit of x3" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="A14" valueReference="25" description="State matrix entry A(row 1, column 4) = -1 (1): d x1/dt per unit of x4" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="A21" valueReference="26" description="State matrix entry A(row 2, column 1) = -Ks/Ms (1/s2): d x2/dt per unit of x1" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="A22" valueReference="27" description="State matrix entry A(row 2, column 2) = -Bs/Ms (1/s): d x2/dt per unit of x2" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="A23" valueReference="28" description="State matrix entry A(row 2, column 3) = 0 (1/s2): d x2/dt per unit of x3" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="A24" valueReference="29" description="State matrix entry A(row 2, column 4) = Bs/Ms (1/s): d x2/dt per unit of x4" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="A31" valueReference="30" description="State matrix entry A(row 3, column 1) = 0 (1/s): d x3/dt per unit of x1" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="A32" valueReference="31" description="State matrix entry A(row 3, column 2) = 0 (1): d x3/dt per unit of x2" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="A33" valueReference="32" description="State matrix entry A(row 3, column 3) = 0 (1/s): d x3/dt per unit of x3" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="A34" valueReference="33" description="State matrix entry A(row 3, column 4) = 1 (1): d x3/dt per unit of x4" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="A41" valueReference="34" description="State matrix entry A(row 4, column 1) = Ks/Mus (1/s2): d x4/dt per unit of x1" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="A42" valueReference="35" description="State matrix entry A(row 4, column 2) = Bs/Mus (1/s): d x4/dt per unit of x2" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="A43" valueReference="36" description="State matrix entry A(row 4, column 3) = -Kus/Mus (1/s2): d x4/dt per unit of x3" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="A44" valueReference="37" description="State matrix entry A(row 4, column 4) = -(Bs+Bus)/Mus (1/s): d x4/dt per unit of x4" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="B11" valueReference="38" description="Input matrix entry B(row 1, column 1) = 0 (1): d x1/dt per unit of zr_dot (column 1 zr_dot, column 2 Fc)" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="B12" valueReference="39" description="Input matrix entry B(row 1, column 2) = 0 (m/(N.s)): d x1/dt per unit of Fc (column 1 zr_dot, column 2 Fc)" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="B21" valueReference="40" description="Input matrix entry B(row 2, column 1) = 0 (1/s): d x2/dt per unit of zr_dot (column 1 zr_dot, column 2 Fc)" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="B22" valueReference="41" description="Input matrix entry B(row 2, column 2) = 1/Ms (1/kg): d x2/dt per unit of Fc (column 1 zr_dot, column 2 Fc)" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="B31" valueReference="42" description="Input matrix entry B(row 3, column 1) = -1 (1): d x3/dt per unit of zr_dot (column 1 zr_dot, column 2 Fc)" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="B32" valueReference="43" description="Input matrix entry B(row 3, column 2) = 0 (m/(N.s)): d x3/dt per unit of Fc (column 1 zr_dot, column 2 Fc)" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="B41" valueReference="44" description="Input matrix entry B(row 4, column 1) = Bus/Mus (1/s): d x4/dt per unit of zr_dot (column 1 zr_dot, column 2 Fc)" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="B42" valueReference="45" description="Input matrix entry B(row 4, column 2) = -1/Mus (1/kg): d x4/dt per unit of Fc (column 1 zr_dot, column 2 Fc)" causality="calculatedParameter" variability="fixed" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="14" dependencies="15 17 18 19"/>
    <Output valueReference="15" dependencies="15"/>
    <Output valueReference="16" dependencies="11 15 17 18 19"/>
    <Output valueReference="17" dependencies="17"/>
    <Output valueReference="18" dependencies="18"/>
    <Output valueReference="19" dependencies="19"/>
    <Output valueReference="20" dependencies="13 15 17 18 19"/>
    <ContinuousStateDerivative valueReference="15"/>
    <ContinuousStateDerivative valueReference="17"/>
    <ContinuousStateDerivative valueReference="20"/>
    <ContinuousStateDerivative valueReference="21"/>
    <InitialUnknown valueReference="14"/>
    <InitialUnknown valueReference="15"/>
    <InitialUnknown valueReference="16"/>
    <InitialUnknown valueReference="17"/>
    <InitialUnknown valueReference="18"/>
    <InitialUnknown valueReference="19"/>
    <InitialUnknown valueReference="20"/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="23"/>
    <InitialUnknown valueReference="24"/>
    <InitialUnknown valueReference="25"/>
    <InitialUnknown valueReference="26"/>
    <InitialUnknown valueReference="27"/>
    <InitialUnknown valueReference="28"/>
    <InitialUnknown valueReference="29"/>
    <InitialUnknown valueReference="30"/>
    <InitialUnknown valueReference="31"/>
    <InitialUnknown valueReference="32"/>
    <InitialUnknown valueReference="33"/>
    <InitialUnknown valueReference="34"/>
    <InitialUnknown valueReference="35"/>
    <InitialUnknown valueReference="36"/>
    <InitialUnknown valueReference="37"/>
    <InitialUnknown valueReference="38"/>
    <InitialUnknown valueReference="39"/>
    <InitialUnknown valueReference="40"/>
    <InitialUnknown valueReference="41"/>
    <InitialUnknown valueReference="42"/>
    <InitialUnknown valueReference="43"/>
    <InitialUnknown valueReference="44"/>
    <InitialUnknown valueReference="45"/>
  </ModelStructure>
</fmiModelDescription>
