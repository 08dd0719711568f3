<?xml version="1.0" encoding="UTF-8"?>
<!-- ODIN closed loop for libcosim (OSP) through the navigation observer in a sea (docs/fmi.md,
     "System structures"): the plant with its noisy sensors (sensors_model = 1,
     sensors_seed = 1) and the harbour's waves (scenarios/harbour.toml's [waves]); OdinNavigation in
     wave_filter mode, told the plant's sensor noise and the sea's wave model, gets the plant's
     eta_measured, nu_measured, sensor_count, the controller's F_th and the plant's reported_health;
     the controller (law 1 with odin-sim's sea tuning, kappa_r shrunk by the wave margin) gets the
     estimate eta_hat, nu_hat. The same system and values as ../../ssp/SystemStructureObserver.ssd
     with its set observer_no_fault_region_law1 (tests/test_system_cosim.py checks both). What
     odin-sim runs with law 1 and the wave_filter observer for a scenario file with sensors = "noisy",
     sensor_seed = 1 and the harbour's [waves], except that libcosim steps the observer on the
     readings one step old (docs/fmi.md). -->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
    <StartTime>0.0</StartTime>
    <BaseStepSize>0.01</BaseStepSize>
    <Algorithm>fixedStep</Algorithm>
    <Simulators>
        <Simulator name="plant" source="../../target/fmu/OdinPlant.fmu" stepSize="0.01">
            <InitialValues>
                <InitialValue variable="fault_time">
                    <Real value="0.0"/>
                </InitialValue>
                <InitialValue variable="fault_health[1]">
                    <Real value="1.0"/>
                </InitialValue>
                <InitialValue variable="fault_health[2]">
                    <Real value="1.0"/>
                </InitialValue>
                <InitialValue variable="fault_health[3]">
                    <Real value="1.0"/>
                </InitialValue>
                <InitialValue variable="fault_health[4]">
                    <Real value="1.0"/>
                </InitialValue>
                <InitialValue variable="fault_health[5]">
                    <Real value="1.0"/>
                </InitialValue>
                <InitialValue variable="fault_health[6]">
                    <Real value="1.0"/>
                </InitialValue>
                <InitialValue variable="fault_health[7]">
                    <Real value="1.0"/>
                </InitialValue>
                <InitialValue variable="fault_health[8]">
                    <Real value="1.0"/>
                </InitialValue>
                <InitialValue variable="sensors_model">
                    <Integer value="1"/>
                </InitialValue>
                <InitialValue variable="sensors_seed">
                    <Integer value="1"/>
                </InitialValue>
                <InitialValue variable="wave_model">
                    <Integer value="1"/>
                </InitialValue>
                <InitialValue variable="wave_seed">
                    <Integer value="3"/>
                </InitialValue>
                <InitialValue variable="wave_height">
                    <Real value="0.3"/>
                </InitialValue>
                <InitialValue variable="wave_period">
                    <Real value="4.0"/>
                </InitialValue>
                <InitialValue variable="wave_direction">
                    <Real value="0.5"/>
                </InitialValue>
                <InitialValue variable="wave_spreading">
                    <Real value="0.2"/>
                </InitialValue>
            </InitialValues>
        </Simulator>
        <Simulator name="controller" source="../../target/fmu/OdinRegionController.fmu" stepSize="0.01">
            <InitialValues>
                <InitialValue variable="reference">
                    <Integer value="1"/>
                </InitialValue>
                <InitialValue variable="kappa_r">
                    <Real value="0.16142695888492814"/>
                </InitialValue>
                <InitialValue variable="law">
                    <Integer value="1"/>
                </InitialValue>
                <InitialValue variable="allocator">
                    <Integer value="0"/>
                </InitialValue>
                <InitialValue variable="fade_band">
                    <Real value="0.1"/>
                </InitialValue>
                <InitialValue variable="K_v[1]">
                    <Real value="200.0"/>
                </InitialValue>
                <InitialValue variable="K_v[2]">
                    <Real value="200.0"/>
                </InitialValue>
                <InitialValue variable="K_v[3]">
                    <Real value="200.0"/>
                </InitialValue>
                <InitialValue variable="K_v[4]">
                    <Real value="1.1"/>
                </InitialValue>
                <InitialValue variable="K_v[5]">
                    <Real value="1.1"/>
                </InitialValue>
                <InitialValue variable="K_v[6]">
                    <Real value="1.1"/>
                </InitialValue>
                <InitialValue variable="disturbance_gain[1]">
                    <Real value="150.0"/>
                </InitialValue>
                <InitialValue variable="disturbance_gain[2]">
                    <Real value="150.0"/>
                </InitialValue>
                <InitialValue variable="disturbance_gain[3]">
                    <Real value="150.0"/>
                </InitialValue>
            </InitialValues>
        </Simulator>
        <Simulator name="navigation" source="../../target/fmu/OdinNavigation.fmu" stepSize="0.01">
            <InitialValues>
                <InitialValue variable="sensor_sigma[1]">
                    <Real value="0.1"/>
                </InitialValue>
                <InitialValue variable="sensor_sigma[2]">
                    <Real value="0.01"/>
                </InitialValue>
                <InitialValue variable="sensor_sigma[3]">
                    <Real value="0.005"/>
                </InitialValue>
                <InitialValue variable="sensor_sigma[4]">
                    <Real value="0.026"/>
                </InitialValue>
                <InitialValue variable="sensor_sigma[5]">
                    <Real value="0.0012"/>
                </InitialValue>
                <InitialValue variable="gyro_rate">
                    <Real value="200.0"/>
                </InitialValue>
                <InitialValue variable="gyro_bias_walk">
                    <Real value="0.0001"/>
                </InitialValue>
                <InitialValue variable="observer">
                    <Integer value="2"/>
                </InitialValue>
                <InitialValue variable="wave_omega0">
                    <Real value="1.576195939168254"/>
                </InitialValue>
                <InitialValue variable="wave_sigma[1]">
                    <Real value="0.06836566973376428"/>
                </InitialValue>
                <InitialValue variable="wave_sigma[2]">
                    <Real value="0.03953609699063766"/>
                </InitialValue>
                <InitialValue variable="wave_sigma[3]">
                    <Real value="0.07897447539173173"/>
                </InitialValue>
            </InitialValues>
        </Simulator>
    </Simulators>
    <Connections>
        <VariableConnection>
            <Variable simulator="plant" name="eta_measured[1]"/>
            <Variable simulator="navigation" name="eta_measured[1]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="eta_measured[2]"/>
            <Variable simulator="navigation" name="eta_measured[2]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="eta_measured[3]"/>
            <Variable simulator="navigation" name="eta_measured[3]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="eta_measured[4]"/>
            <Variable simulator="navigation" name="eta_measured[4]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="eta_measured[5]"/>
            <Variable simulator="navigation" name="eta_measured[5]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="eta_measured[6]"/>
            <Variable simulator="navigation" name="eta_measured[6]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="nu_measured[1]"/>
            <Variable simulator="navigation" name="nu_measured[1]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="nu_measured[2]"/>
            <Variable simulator="navigation" name="nu_measured[2]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="nu_measured[3]"/>
            <Variable simulator="navigation" name="nu_measured[3]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="nu_measured[4]"/>
            <Variable simulator="navigation" name="nu_measured[4]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="nu_measured[5]"/>
            <Variable simulator="navigation" name="nu_measured[5]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="nu_measured[6]"/>
            <Variable simulator="navigation" name="nu_measured[6]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="sensor_count[1]"/>
            <Variable simulator="navigation" name="sensor_count[1]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="sensor_count[2]"/>
            <Variable simulator="navigation" name="sensor_count[2]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="sensor_count[3]"/>
            <Variable simulator="navigation" name="sensor_count[3]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="sensor_count[4]"/>
            <Variable simulator="navigation" name="sensor_count[4]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="sensor_count[5]"/>
            <Variable simulator="navigation" name="sensor_count[5]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="controller" name="F_th[1]"/>
            <Variable simulator="navigation" name="F_th[1]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="controller" name="F_th[2]"/>
            <Variable simulator="navigation" name="F_th[2]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="controller" name="F_th[3]"/>
            <Variable simulator="navigation" name="F_th[3]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="controller" name="F_th[4]"/>
            <Variable simulator="navigation" name="F_th[4]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="controller" name="F_th[5]"/>
            <Variable simulator="navigation" name="F_th[5]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="controller" name="F_th[6]"/>
            <Variable simulator="navigation" name="F_th[6]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="controller" name="F_th[7]"/>
            <Variable simulator="navigation" name="F_th[7]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="controller" name="F_th[8]"/>
            <Variable simulator="navigation" name="F_th[8]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="reported_health[1]"/>
            <Variable simulator="navigation" name="thruster_health[1]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="reported_health[2]"/>
            <Variable simulator="navigation" name="thruster_health[2]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="reported_health[3]"/>
            <Variable simulator="navigation" name="thruster_health[3]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="reported_health[4]"/>
            <Variable simulator="navigation" name="thruster_health[4]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="reported_health[5]"/>
            <Variable simulator="navigation" name="thruster_health[5]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="reported_health[6]"/>
            <Variable simulator="navigation" name="thruster_health[6]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="reported_health[7]"/>
            <Variable simulator="navigation" name="thruster_health[7]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="reported_health[8]"/>
            <Variable simulator="navigation" name="thruster_health[8]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="navigation" name="eta_hat[1]"/>
            <Variable simulator="controller" name="eta[1]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="navigation" name="eta_hat[2]"/>
            <Variable simulator="controller" name="eta[2]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="navigation" name="eta_hat[3]"/>
            <Variable simulator="controller" name="eta[3]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="navigation" name="eta_hat[4]"/>
            <Variable simulator="controller" name="eta[4]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="navigation" name="eta_hat[5]"/>
            <Variable simulator="controller" name="eta[5]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="navigation" name="eta_hat[6]"/>
            <Variable simulator="controller" name="eta[6]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="navigation" name="nu_hat[1]"/>
            <Variable simulator="controller" name="nu[1]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="navigation" name="nu_hat[2]"/>
            <Variable simulator="controller" name="nu[2]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="navigation" name="nu_hat[3]"/>
            <Variable simulator="controller" name="nu[3]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="navigation" name="nu_hat[4]"/>
            <Variable simulator="controller" name="nu[4]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="navigation" name="nu_hat[5]"/>
            <Variable simulator="controller" name="nu[5]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="navigation" name="nu_hat[6]"/>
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
        <VariableConnection>
            <Variable simulator="plant" name="reported_health[1]"/>
            <Variable simulator="controller" name="thruster_health[1]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="reported_health[2]"/>
            <Variable simulator="controller" name="thruster_health[2]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="reported_health[3]"/>
            <Variable simulator="controller" name="thruster_health[3]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="reported_health[4]"/>
            <Variable simulator="controller" name="thruster_health[4]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="reported_health[5]"/>
            <Variable simulator="controller" name="thruster_health[5]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="reported_health[6]"/>
            <Variable simulator="controller" name="thruster_health[6]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="reported_health[7]"/>
            <Variable simulator="controller" name="thruster_health[7]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="reported_health[8]"/>
            <Variable simulator="controller" name="thruster_health[8]"/>
        </VariableConnection>
    </Connections>
</OspSystemStructure>
