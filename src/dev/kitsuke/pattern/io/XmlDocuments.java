package dev.kitsuke.pattern.io;

import dev.kitsuke.io.BadInputException;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import javax.xml.XMLConstants;
import javax.xml.parsers.DocumentBuilder;
import javax.xml.parsers.DocumentBuilderFactory;
import javax.xml.parsers.ParserConfigurationException;
import org.w3c.dom.Document;
import org.xml.sax.SAXException;
import org.xml.sax.SAXParseException;

/**
 * Parses XML the safe way for files from anywhere: no external DTDs or entities, secure processing on;
 * a document that cannot be used gives a BadInputException naming the file (and the line).
 */
final class XmlDocuments {
    private XmlDocuments() {
    }

    /**
     * @param bytes the document
     * @param name  the file name, for messages
     * @return the parsed document, namespace-aware
     * @throws BadInputException when it is not well-formed XML (with the line) or cannot be read
     */
    static Document parse(byte[] bytes, String name) {
        try {
            DocumentBuilderFactory f = DocumentBuilderFactory.newInstance();
            f.setNamespaceAware(true);
            f.setFeature(XMLConstants.FEATURE_SECURE_PROCESSING, true);
            f.setFeature("http://apache.org/xml/features/nonvalidating/load-external-dtd", false);
            f.setFeature("http://xml.org/sax/features/external-general-entities", false);
            f.setFeature("http://xml.org/sax/features/external-parameter-entities", false);
            f.setExpandEntityReferences(false);
            DocumentBuilder b = f.newDocumentBuilder();
            b.setErrorHandler(null);
            return b.parse(new ByteArrayInputStream(bytes));
        } catch (SAXParseException e) {
            throw new BadInputException(name + ":" + e.getLineNumber(), "not well-formed XML (" + firstLine(e.getMessage()) + ")");
        } catch (SAXException | IOException | ParserConfigurationException e) {
            throw new BadInputException(name, "not readable as XML (" + firstLine(e.getMessage()) + ")");
        }
    }

    private static String firstLine(String s) {
        if (s == null) return "no detail";
        int i = s.indexOf('\n');
        return i < 0 ? s : s.substring(0, i);
    }
}
