<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="ActiveSuspension"
  guid="{f7ad572f-01de-f7d9-0549-b54208cb340a}"
  description="Active suspension plant (lab experiment 10, Quanser ASE-like): sprung and unsprung mass, suspension and tyre spring-dampers, actuator force Fc between body and tyre; states x1..x4, A and B as calculated parameters"
  version="0.1.0"
  generationTool="vdcosim fmi2-export 0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <ModelExchange
    modelIdentifier="ActiveSuspension"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <CoSimulation
    modelIdentifier="ActiveSuspension"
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
    <Category name="logStatusError" description="Errors: the reason of every fmi2Error (always logged)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="5" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="Ms" valueReference="1" description="Sprung mass (vehicle body, top plate); default of the Quanser ASE&apos;s order (issue 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="2.45"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="Mus" valueReference="2" description="Unsprung mass (tyre, middle plate)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="Ks" valueReference="3" description="Suspension spring stiffness (between body and tyre)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="900"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="Kus" valueReference="4" description="Tyre spring stiffness (between tyre and road)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="2500"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="Bs" valueReference="5" description="Suspension damping (between body and tyre)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="7.5"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="Bus" valueReference="6" description="Tyre damping (between tyre and road)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="5"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="x1_0" valueReference="7" description="Initial suspension travel x1 = zs - zus (from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="x2_0" valueReference="8" description="Initial body velocity x2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="x3_0" valueReference="9" description="Initial tyre deflection x3 = zus - zr (relative to the road height zr at the start time)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="x4_0" valueReference="10" description="Initial tyre (wheel) velocity x4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="zr" valueReference="11" description="Road height under the tyre (held over each communication step; may jump, e.g. a square road)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="zr_dot" valueReference="12" description="Road height rate, seen by the tyre damper Bus (0 for a piecewise-constant road)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="Fc" valueReference="13" description="Actuator force between body and tyre, positive pushing them apart (body up, tyre down)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="x1" valueReference="14" description="State x1 = zs - zus: suspension travel (positive: extension)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="x2" valueReference="15" description="State x2 = d zs/dt: body (sprung-mass) velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="18"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="x3" valueReference="16" description="State x3 = zus - zr: tyre deflection (negative: compression beyond static)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="x4" valueReference="17" description="State x4 = d zus/dt: tyre (unsprung-mass) velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="19"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="zs" valueReference="18" description="Body (sprung-mass, top plate) position from static equilibrium" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="zus" valueReference="19" description="Tyre (unsprung-mass, middle plate) position from static equilibrium" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="acc_s" valueReference="20" description="Body (sprung-mass) acceleration (-Ks x1 - Bs (x2 - x4) + Fc) / Ms" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="15"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="acc_us" valueReference="21" description="Tyre (unsprung-mass) acceleration (Ks x1 + Bs (x2 - x4) - Kus x3 - Bus (x4 - zr_dot) - Fc) / Mus: the derivative of x4 for Model Exchange" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="17"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="A11" valueReference="22" description="State matrix entry A(row 1, column 1) = 0 (1/s): d x1/dt per unit of x1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="A12" valueReference="23" description="State matrix entry A(row 1, column 2) = 1 (1): d x1/dt per unit of x2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="A13" valueReference="24" description="State matrix entry A(row 1, column 3) = 0 (1/s): d x1/dt per unit of x3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="A14" valueReference="25" description="State matrix entry A(row 1, column 4) = -1 (1): d x1/dt per unit of x4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="A21" valueReference="26" description="State matrix entry A(row 2, column 1) = -Ks/Ms (1/s2): d x2/dt per unit of x1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="A22" valueReference="27" description="State matrix entry A(row 2, column 2) = -Bs/Ms (1/s): d x2/dt per unit of x2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="A23" valueReference="28" description="State matrix entry A(row 2, column 3) = 0 (1/s2): d x2/dt per unit of x3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="A24" valueReference="29" description="State matrix entry A(row 2, column 4) = Bs/Ms (1/s): d x2/dt per unit of x4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="A31" valueReference="30" description="State matrix entry A(row 3, column 1) = 0 (1/s): d x3/dt per unit of x1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="A32" valueReference="31" description="State matrix entry A(row 3, column 2) = 0 (1): d x3/dt per unit of x2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="A33" valueReference="32" description="State matrix entry A(row 3, column 3) = 0 (1/s): d x3/dt per unit of x3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="A34" valueReference="33" description="State matrix entry A(row 3, column 4) = 1 (1): d x3/dt per unit of x4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="A41" valueReference="34" description="State matrix entry A(row 4, column 1) = Ks/Mus (1/s2): d x4/dt per unit of x1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="A42" valueReference="35" description="State matrix entry A(row 4, column 2) = Bs/Mus (1/s): d x4/dt per unit of x2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="A43" valueReference="36" description="State matrix entry A(row 4, column 3) = -Kus/Mus (1/s2): d x4/dt per unit of x3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="A44" valueReference="37" description="State matrix entry A(row 4, column 4) = -(Bs+Bus)/Mus (1/s): d x4/dt per unit of x4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="B11" valueReference="38" description="Input matrix entry B(row 1, column 1) = 0 (1): d x1/dt per unit of zr_dot (column 1 zr_dot, column 2 Fc)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="B12" valueReference="39" description="Input matrix entry B(row 1, column 2) = 0 (m/(N.s)): d x1/dt per unit of Fc (column 1 zr_dot, column 2 Fc)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="B21" valueReference="40" description="Input matrix entry B(row 2, column 1) = 0 (1/s): d x2/dt per unit of zr_dot (column 1 zr_dot, column 2 Fc)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="B22" valueReference="41" description="Input matrix entry B(row 2, column 2) = 1/Ms (1/kg): d x2/dt per unit of Fc (column 1 zr_dot, column 2 Fc)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="B31" valueReference="42" description="Input matrix entry B(row 3, column 1) = -1 (1): d x3/dt per unit of zr_dot (column 1 zr_dot, column 2 Fc)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="B32" valueReference="43" description="Input matrix entry B(row 3, column 2) = 0 (m/(N.s)): d x3/dt per unit of Fc (column 1 zr_dot, column 2 Fc)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="B41" valueReference="44" description="Input matrix entry B(row 4, column 1) = Bus/Mus (1/s): d x4/dt per unit of zr_dot (column 1 zr_dot, column 2 Fc)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="B42" valueReference="45" description="Input matrix entry B(row 4, column 2) = -1/Mus (1/kg): d x4/dt per unit of Fc (column 1 zr_dot, column 2 Fc)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="14" dependencies="15 17 18 19"/>
      <Unknown index="15" dependencies="15"/>
      <Unknown index="16" dependencies="11 15 17 18 19"/>
      <Unknown index="17" dependencies="17"/>
      <Unknown index="18" dependencies="18"/>
      <Unknown index="19" dependencies="19"/>
      <Unknown index="20" dependencies="13 15 17 18 19"/>
    </Outputs>
    <Derivatives>
      <Unknown index="15"/>
      <Unknown index="17"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
