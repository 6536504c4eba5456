"""Writes the plugin's server-manager XML with the shared base proxies expanded.

LaplaceBeltrami.xml keeps the properties that several filters share in base proxies (group
laplacebeltrami_base: CellSettings, OperatorSettings, SpectrumSettings), inherited with base_proxygroup /
base_proxyname. ParaView resolves that inheritance when it loads the XML, but the help pages that
paraview_add_plugin generates from the XML list only a proxy's own properties, and list the base
proxies as if they were filters. This script copies every inherited property and PropertyGroup
into the filters that use it (the base's first, in their order, as ParaView orders them), drops
the base_proxy attributes that point into the base group, and drops that group. The result defines
the same proxies with the same properties, and the help pages show all of them.

usage: python3 FlattenProxies.py IN.xml OUT.xml   (prints "changed" when it rewrote OUT.xml)
"""
import copy
import sys
import xml.etree.ElementTree as ET

BASE_GROUP = "laplacebeltrami_base"


def flatten(root):
    bases = {}
    for group in root.findall("ProxyGroup"):
        if group.get("name") == BASE_GROUP:
            for proxy in group:
                bases[proxy.get("name")] = proxy

    def inherited(proxy):
        """The property and PropertyGroup elements of the base chain of proxy, outermost first."""
        if proxy.get("base_proxygroup") != BASE_GROUP:
            return []
        base = bases[proxy.get("base_proxyname")]
        own = [e for e in base if e.tag.endswith("Property") or e.tag == "PropertyGroup"]
        return inherited(base) + own

    for group in root.findall("ProxyGroup"):
        if group.get("name") == BASE_GROUP:
            continue
        for proxy in group:
            extra = inherited(proxy)
            if not extra:
                continue
            for attribute in ("base_proxygroup", "base_proxyname"):
                del proxy.attrib[attribute]
            names = {e.get("name") for e in proxy if e.tag.endswith("Property")}
            # After the proxy's Documentation, before its own properties.
            position = 1 if len(proxy) and proxy[0].tag == "Documentation" else 0
            for element in extra:
                if element.tag.endswith("Property") and element.get("name") in names:
                    continue  # overridden by the proxy itself
                proxy.insert(position, copy.deepcopy(element))
                position += 1
    for group in root.findall("ProxyGroup"):
        if group.get("name") == BASE_GROUP:
            root.remove(group)
    return root


def main(source, target):
    tree = ET.parse(source)
    flatten(tree.getroot())
    text = ET.tostring(tree.getroot(), encoding="unicode")
    try:
        with open(target) as f:
            if f.read() == text:
                return 0  # unchanged: keep the time stamp, so that nothing rebuilds
    except OSError:
        pass
    with open(target, "w") as f:
        f.write(text)
    print("changed")  # CMakeLists.txt then has the help pages regenerated
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
