<?xml version="1.0" encoding="UTF-8"?>
<!-- ODIN closed loop for libcosim (OSP): the rapier plant and the region controller at the
     scenario's 0.01 s step. The controller follows its built-in path (reference = 1), so no
     eta_d connection is needed. kappa_r is region control's; the test sets 0.001 for
     conventional tracking with execution.real_initial_value. Thruster faults are a scenario
     (fault_1_5_at_120s.json), not part of the structure. -->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
    <StartTime>0.0</StartTime>
    <BaseStepSize>0.01</BaseStepSize>
    <Algorithm>fixedStep</Algorithm>
    <Simulators>
        <Simulator name="plant" source="../target/fmu/OdinPlant.fmu" stepSize="0.01"/>
        <Simulator name="controller" source="../target/fmu/OdinRegionController.fmu" stepSize="0.01">
            <InitialValues>
                <InitialValue variable="reference">
                    <Integer value="1"/>
                </InitialValue>
                <InitialValue variable="kappa_r">
                    <Real value="0.25"/>
                </InitialValue>
            </InitialValues>
        </Simulator>
    </Simulators>
    <Connections>
        <VariableConnection>
            <Variable simulator="plant" name="eta[1]"/>
            <Variable simulator="controller" name="eta[1]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="eta[2]"/>
            <Variable simulator="controller" name="eta[2]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="eta[3]"/>
            <Variable simulator="controller" name="eta[3]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="eta[4]"/>
            <Variable simulator="controller" name="eta[4]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="eta[5]"/>
            <Variable simulator="controller" name="eta[5]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="eta[6]"/>
            <Variable simulator="controller" name="eta[6]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="nu[1]"/>
            <Variable simulator="controller" name="nu[1]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="nu[2]"/>
            <Variable simulator="controller" name="nu[2]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="nu[3]"/>
            <Variable simulator="controller" name="nu[3]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="nu[4]"/>
            <Variable simulator="controller" name="nu[4]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="nu[5]"/>
            <Variable simulator="controller" name="nu[5]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="nu[6]"/>
            <Variable simulator="controller" name="nu[6]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="controller" name="F_th[1]"/>
            <Variable simulator="plant" name="F_th[1]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="controller" name="F_th[2]"/>
            <Variable simulator="plant" name="F_th[2]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="controller" name="F_th[3]"/>
            <Variable simulator="plant" name="F_th[3]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="controller" name="F_th[4]"/>
            <Variable simulator="plant" name="F_th[4]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="controller" name="F_th[5]"/>
            <Variable simulator="plant" name="F_th[5]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="controller" name="F_th[6]"/>
            <Variable simulator="plant" name="F_th[6]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="controller" name="F_th[7]"/>
            <Variable simulator="plant" name="F_th[7]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="controller" name="F_th[8]"/>
            <Variable simulator="plant" name="F_th[8]"/>
        </VariableConnection>
    </Connections>
</OspSystemStructure>
