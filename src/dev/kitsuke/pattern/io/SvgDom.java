package dev.kitsuke.pattern.io;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.w3c.dom.Element;
import org.w3c.dom.NodeList;

/** Small reads of SVG elements for the readers: names, attributes, classes, descendants, and how a message names an element. */
final class SvgDom {
    private SvgDom() {
    }

    /** How a message names an element: {@code file.svg: <path id="front">}. */
    static String where(String file, Element e) {
        String id = attr(e, "id");
        return file + ": <" + local(e) + (id != null ? " id=\"" + id + "\"" : "") + ">";
    }

    static List<Element> descendants(Element root, String tag) {
        NodeList nl = root.getElementsByTagNameNS("*", tag);
        List<Element> out = new ArrayList<>(nl.getLength());
        for (int i = 0; i < nl.getLength(); i++) out.add((Element) nl.item(i));
        return out;
    }

    static String local(Element e) {
        return e.getLocalName() != null ? e.getLocalName() : e.getTagName();
    }

    static String attr(Element e, String a) {
        return e.hasAttribute(a) ? e.getAttribute(a) : null;
    }

    static Set<String> classes(Element e) {
        String c = attr(e, "class");
        return c == null || c.isBlank() ? Set.of() : new HashSet<>(Arrays.asList(c.strip().split("\\s+")));
    }
}
