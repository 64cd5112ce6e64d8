<?xml version="1.0" encoding="utf-8" ?>
<OspModelDescription xmlns="http://opensimulationplatform.com/MSMI/OSPModelDescription" version="0.1">
    <VariableGroups>
        <Generic name="base">
            <LinearDisplacement name="base position"><Variable ref="x_base"/></LinearDisplacement>
            <LinearVelocity name="base velocity"><Variable ref="v_base"/></LinearVelocity>
        </Generic>
        <Generic name="mass">
            <LinearDisplacement name="position"><Variable ref="x"/></LinearDisplacement>
            <LinearVelocity name="velocity"><Variable ref="v"/></LinearVelocity>
        </Generic>
    </VariableGroups>
</OspModelDescription>
