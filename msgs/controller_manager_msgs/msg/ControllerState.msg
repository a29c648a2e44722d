string name
string state
string type
HardwareInterfaceResources[] claimed_resources
