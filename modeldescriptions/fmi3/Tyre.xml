<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="Tyre"
  instantiationToken="{5aaa5676-2bd4-813b-d6d0-5e6f1e42bf7a}"
  description="Magic Formula tyre (lab experiment 4): Fx, Fy = Fz D sin(C atan(B s - E (B s - atan(B s)))) in kappa and alpha, combined slip, aligning torque; dry/wet tarmac, snow, ice"
  version="0.1.0"
  generationTool="vdcosim fmi2-export 0.1.0"
  variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="Tyre"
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
    <EnumerationType name="Surface" description="Road surface: the lab manual&apos;s Magic Formula coefficients B, C, D, E (both directions)">
      <Item name="DryTarmac" value="1" description="dry tarmac: B 10, C 1.9, D 1, E 0.97"/>
      <Item name="WetTarmac" value="2" description="wet tarmac: B 12, C 2.3, D 0.82, E 1"/>
      <Item name="Snow" value="3" description="snow: B 5, C 2, D 0.3, E 1"/>
      <Item name="Ice" value="4" description="ice: B 4, C 2, D 0.1, E 1"/>
      <Item name="Custom" value="5" description="the parameters B, C, D, E"/>
      <Item name="DataSet" value="6" description="a tyre data set: Bx, Cx, Dx, Ex (longitudinal), By, Cy, Dy, Ey (lateral), load dependence Fz0, dDx, dDy, dKx, dKy (the Vehicle&apos;s tyre_f.* / tyre_r.*)"/>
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
    <Enumeration name="surface" valueReference="1" description="Road surface: selects the lab manual&apos;s coefficients (both directions), or Custom for B, C, D, E" causality="parameter" variability="fixed" initial="exact" declaredType="Surface" start="1"/>
    <Float64 name="B" valueReference="2" description="Stiffness factor B (used when surface = Custom), &gt; 0" causality="parameter" variability="fixed" initial="exact" unit="1" start="10"/>
    <Float64 name="C" valueReference="3" description="Shape factor C (used when surface = Custom), &gt; 0" causality="parameter" variability="fixed" initial="exact" unit="1" start="1.9"/>
    <Float64 name="D" valueReference="4" description="Peak factor D = peak friction coefficient (used when surface = Custom), &gt; 0" causality="parameter" variability="fixed" initial="exact" unit="1" start="1"/>
    <Float64 name="E" valueReference="5" description="Curvature factor E (used when surface = Custom), &lt;= 1" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.97"/>
    <Float64 name="Bx" valueReference="6" description="Longitudinal stiffness factor Bx (&gt; 0) [used when surface = DataSet]" causality="parameter" variability="fixed" initial="exact" unit="1" start="10"/>
    <Float64 name="Cx" valueReference="7" description="Longitudinal shape factor Cx (&gt; 1: the curve must have a peak) [used when surface = DataSet]" causality="parameter" variability="fixed" initial="exact" unit="1" start="1.9"/>
    <Float64 name="Dx" valueReference="8" description="Longitudinal peak factor Dx at the nominal load Fz0 (&gt; 0) [used when surface = DataSet]" causality="parameter" variability="fixed" initial="exact" unit="1" start="1"/>
    <Float64 name="Ex" valueReference="9" description="Longitudinal curvature factor Ex (&lt;= 1) [used when surface = DataSet]" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.97"/>
    <Float64 name="By" valueReference="10" description="Lateral stiffness factor By (&gt; 0); cornering stiffness at Fz0 = By Cy Dy Fz0 [used when surface = DataSet]" causality="parameter" variability="fixed" initial="exact" unit="1" start="10"/>
    <Float64 name="Cy" valueReference="11" description="Lateral shape factor Cy (&gt; 1: the curve must have a peak) [used when surface = DataSet]" causality="parameter" variability="fixed" initial="exact" unit="1" start="1.9"/>
    <Float64 name="Dy" valueReference="12" description="Lateral peak factor Dy at the nominal load Fz0 (&gt; 0) [used when surface = DataSet]" causality="parameter" variability="fixed" initial="exact" unit="1" start="1"/>
    <Float64 name="Ey" valueReference="13" description="Lateral curvature factor Ey (&lt;= 1) [used when surface = DataSet]" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.97"/>
    <Float64 name="Fz0" valueReference="14" description="Nominal load Fz0 of the load dependence (&gt; 0) [used when surface = DataSet]" causality="parameter" variability="fixed" initial="exact" unit="N" start="4000"/>
    <Float64 name="dDx" valueReference="15" description="Load sensitivity of Dx: Dx(Fz) = Dx (1 + dDx (Fz - Fz0)/Fz0), the peak force held beyond its maximum; in [-1, 0], 0: none [used when surface = DataSet]" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1" max="0" start="0"/>
    <Float64 name="dDy" valueReference="16" description="Load sensitivity of Dy: Dy(Fz) = Dy (1 + dDy (Fz - Fz0)/Fz0), the peak force held beyond its maximum; in [-1, 0], 0: none [used when surface = DataSet]" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1" max="0" start="0"/>
    <Float64 name="dKx" valueReference="17" description="Load sensitivity of the slip stiffness: K(Fz) = Bx Cx Dx Fz (1 + dKx (Fz - Fz0)/Fz0); in [-1, 0], 0: none [used when surface = DataSet]" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1" max="0" start="0"/>
    <Float64 name="dKy" valueReference="18" description="Load sensitivity of the cornering stiffness: K(Fz) = By Cy Dy Fz (1 + dKy (Fz - Fz0)/Fz0); in [-1, 0], 0: none [used when surface = DataSet]" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1" max="0" start="0"/>
    <Boolean name="combined_slip" valueReference="19" description="Combined slip by the normalized-slip friction ellipse (false: Fx from kappa alone, Fy from alpha alone)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="t0" valueReference="20" description="Pneumatic trail at zero slip (brush model: a third of the half contact length), &gt;= 0" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.03"/>
    <Float64 name="kappa" valueReference="21" description="Longitudinal slip (positive: driving, -1: locked wheel)" causality="input" variability="continuous" unit="1" start="0"/>
    <Float64 name="alpha" valueReference="22" description="Slip angle (positive gives positive Fy)" causality="input" variability="continuous" unit="rad" start="0"/>
    <Float64 name="Fz" valueReference="23" description="Vertical wheel load (&lt;= 0: wheel lifted, no forces); start = the manual&apos;s 2000 kg * 9.81 / 4" causality="input" variability="continuous" unit="N" start="4905"/>
    <Float64 name="Fx" valueReference="24" description="Longitudinal tyre force" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="Fy" valueReference="25" description="Lateral tyre force" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="Mz" valueReference="26" description="Self-aligning torque -t Fy" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="mu_x" valueReference="27" description="Longitudinal friction coefficient Fx/Fz (0 when Fz &lt;= 0)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="mu_y" valueReference="28" description="Lateral friction coefficient Fy/Fz (0 when Fz &lt;= 0)" causality="output" variability="continuous" initial="calculated" unit="1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="24" dependencies="21 22 23"/>
    <Output valueReference="25" dependencies="21 22 23"/>
    <Output valueReference="26" dependencies="21 22 23"/>
    <Output valueReference="27" dependencies="21 22 23"/>
    <Output valueReference="28" dependencies="21 22 23"/>
    <InitialUnknown valueReference="24"/>
    <InitialUnknown valueReference="25"/>
    <InitialUnknown valueReference="26"/>
    <InitialUnknown valueReference="27"/>
    <InitialUnknown valueReference="28"/>
  </ModelStructure>
</fmiModelDescription>
