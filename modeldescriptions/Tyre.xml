<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Tyre"
  guid="{fdd3ea70-2c32-df6d-fee6-d9ccb5a62697}"
  description="Magic Formula tyre (lab experiment 4): Fx, Fy = Fz D sin(C atan(B s - E (B s - atan(B s)))) in kappa and alpha, combined slip, aligning torque; dry/wet tarmac, snow, ice"
  version="0.1.0"
  generationTool="vdcosim fmi2-export 0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="Tyre"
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
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Surface" description="Road surface: the lab manual&apos;s Magic Formula coefficients B, C, D, E (both directions)">
      <Enumeration>
        <Item name="DryTarmac" value="1" description="dry tarmac: B 10, C 1.9, D 1, E 0.97"/>
        <Item name="WetTarmac" value="2" description="wet tarmac: B 12, C 2.3, D 0.82, E 1"/>
        <Item name="Snow" value="3" description="snow: B 5, C 2, D 0.3, E 1"/>
        <Item name="Ice" value="4" description="ice: B 4, C 2, D 0.1, E 1"/>
        <Item name="Custom" value="5" description="the parameters B, C, D, E"/>
        <Item name="DataSet" value="6" description="a tyre data set: Bx, Cx, Dx, Ex (longitudinal), By, Cy, Dy, Ey (lateral), load dependence Fz0, dDx, dDy, dKx, dKy (the Vehicle&apos;s tyre_f.* / tyre_r.*)"/>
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
    <ScalarVariable name="surface" valueReference="1" description="Road surface: selects the lab manual&apos;s coefficients (both directions), or Custom for B, C, D, E" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Surface" start="1"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="B" valueReference="2" description="Stiffness factor B (used when surface = Custom), &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="10"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="C" valueReference="3" description="Shape factor C (used when surface = Custom), &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.9"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="D" valueReference="4" description="Peak factor D = peak friction coefficient (used when surface = Custom), &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="E" valueReference="5" description="Curvature factor E (used when surface = Custom), &lt;= 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.97"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="Bx" valueReference="6" description="Longitudinal stiffness factor Bx (&gt; 0) [used when surface = DataSet]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="10"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="Cx" valueReference="7" description="Longitudinal shape factor Cx (&gt; 1: the curve must have a peak) [used when surface = DataSet]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.9"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="Dx" valueReference="8" description="Longitudinal peak factor Dx at the nominal load Fz0 (&gt; 0) [used when surface = DataSet]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="Ex" valueReference="9" description="Longitudinal curvature factor Ex (&lt;= 1) [used when surface = DataSet]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.97"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="By" valueReference="10" description="Lateral stiffness factor By (&gt; 0); cornering stiffness at Fz0 = By Cy Dy Fz0 [used when surface = DataSet]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="10"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="Cy" valueReference="11" description="Lateral shape factor Cy (&gt; 1: the curve must have a peak) [used when surface = DataSet]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.9"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="Dy" valueReference="12" description="Lateral peak factor Dy at the nominal load Fz0 (&gt; 0) [used when surface = DataSet]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="Ey" valueReference="13" description="Lateral curvature factor Ey (&lt;= 1) [used when surface = DataSet]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.97"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="Fz0" valueReference="14" description="Nominal load Fz0 of the load dependence (&gt; 0) [used when surface = DataSet]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="4000"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="dDx" valueReference="15" description="Load sensitivity of Dx: Dx(Fz) = Dx (1 + dDx (Fz - Fz0)/Fz0), the peak force held beyond its maximum; in [-1, 0], 0: none [used when surface = DataSet]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1" max="0" start="0"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="dDy" valueReference="16" description="Load sensitivity of Dy: Dy(Fz) = Dy (1 + dDy (Fz - Fz0)/Fz0), the peak force held beyond its maximum; in [-1, 0], 0: none [used when surface = DataSet]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1" max="0" start="0"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="dKx" valueReference="17" description="Load sensitivity of the slip stiffness: K(Fz) = Bx Cx Dx Fz (1 + dKx (Fz - Fz0)/Fz0); in [-1, 0], 0: none [used when surface = DataSet]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1" max="0" start="0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="dKy" valueReference="18" description="Load sensitivity of the cornering stiffness: K(Fz) = By Cy Dy Fz (1 + dKy (Fz - Fz0)/Fz0); in [-1, 0], 0: none [used when surface = DataSet]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1" max="0" start="0"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="combined_slip" valueReference="19" description="Combined slip by the normalized-slip friction ellipse (false: Fx from kappa alone, Fy from alpha alone)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="t0" valueReference="20" description="Pneumatic trail at zero slip (brush model: a third of the half contact length), &gt;= 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.03"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="kappa" valueReference="21" description="Longitudinal slip (positive: driving, -1: locked wheel)" causality="input" variability="continuous">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="alpha" valueReference="22" description="Slip angle (positive gives positive Fy)" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="Fz" valueReference="23" description="Vertical wheel load (&lt;= 0: wheel lifted, no forces); start = the manual&apos;s 2000 kg * 9.81 / 4" causality="input" variability="continuous">
      <Real unit="N" start="4905"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="Fx" valueReference="24" description="Longitudinal tyre force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="Fy" valueReference="25" description="Lateral tyre force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="Mz" valueReference="26" description="Self-aligning torque -t Fy" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="mu_x" valueReference="27" description="Longitudinal friction coefficient Fx/Fz (0 when Fz &lt;= 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="mu_y" valueReference="28" description="Lateral friction coefficient Fy/Fz (0 when Fz &lt;= 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="24" dependencies="21 22 23"/>
      <Unknown index="25" dependencies="21 22 23"/>
      <Unknown index="26" dependencies="21 22 23"/>
      <Unknown index="27" dependencies="21 22 23"/>
      <Unknown index="28" dependencies="21 22 23"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
