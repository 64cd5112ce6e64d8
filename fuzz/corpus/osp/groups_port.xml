<?xml version="1.0" encoding="utf-8" ?>
<OspModelDescription xmlns="http://opensimulationplatform.com/MSMI/OSPModelDescription" version="0.1">
  <VariableGroups>
    <LinearMechanicalPort name="actuator port">
      <Force name="actuator force"><Variable ref="Fc"/></Force>
      <Generic name="state"><Variable ref="x1"/><Variable ref="x2"/><Variable ref="x3"/><Variable ref="x4"/></Generic>
    </LinearMechanicalPort>
    <Generic name="road contact"><Variable ref="zr"/><Variable ref="zr_dot"/></Generic>
  </VariableGroups>
</OspModelDescription>
